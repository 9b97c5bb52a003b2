<!--
  FlyAware aerial manipulator: a 240 mm X quadrotor with a 3-RSS delta arm below it and a
  D435i-like RGB-D camera on the front. Frames as in REFERENCE.md: `base_link` (FLU) at O_B,
  the CoM of the unloaded vehicle; O_M, the centre of the three servo axes, 6 cm below O_B.

  Mass and inertia: the base body's <inertial> below is nominal. The simulator calibrates it
  at load time so that the whole unloaded AM (base + arm at the reference pose theta = 0.5 rad)
  has m_a = 1.379 kg, CoM at O_B and J_a = diag(9.2, 10.5, 14.7) g m^2 (paper, Table I), the
  values of config/platform.yaml. The arm's moving parts weigh 42 g (3 %, as in the paper).

  Rotors: actuators `thrust1..4` take thrust [N] along the rotor axis; their gear carries the
  yaw reaction torque c_Q / c_T (m). The simulator's motor model (first order, tau_m) turns
  commanded rotor speeds into these thrusts, T = c_T w^2. Rotor order and spin as PX4's quad X:
  1 front-right CCW, 2 rear-left CCW, 3 front-left CW, 4 rear-right CW.

  Delta arm: geometry R = 0.067, r = 0.024, L = 0.100, l = 0.160 m. Each forearm is a
  parallelogram of two rods (ball joints at the elbow) closed on the end-effector platform by
  `connect` constraints; the platform is a top-level free body (MuJoCo allows a free joint
  only there). The model is assembled at qpos0 (theta = 0: upper arms horizontal).
-->
<mujoco model="aerial_manipulator">
  <compiler angle="radian" inertiafromgeom="auto"/>
  <option timestep="0.001" gravity="0 0 -9.81" integrator="Euler"/>

  <default>
    <default class="vehicle">
      <geom contype="1" conaffinity="1" friction="0.8 0.01 0.001" rgba="0.15 0.15 0.17 1"/>
    </default>
    <default class="vehicle_visual">
      <geom contype="0" conaffinity="0" group="1"/>
    </default>
    <default class="arm_visual">
      <geom contype="0" conaffinity="0" group="1" rgba="0.7 0.7 0.72 1"/>
    </default>
    <equality solref="0.002 1" solimp="0.99 0.999 0.001"/>
  </default>

  <worldbody>
    <body name="base_link" pos="0 0 0.235">
      <freejoint name="base_free"/>
      <inertial pos="0 0 0.002" mass="1.337" diaginertia="0.0085 0.0097 0.0146"/>
      <site name="imu" pos="0 0 0" size="0.005"/>
      <site name="manipulator" pos="0 0 -0.06" size="0.004"/>
      <geom class="vehicle" type="box" size="0.05 0.05 0.02" pos="0 0 0"/>
      <geom class="vehicle_visual" type="box" size="0.035 0.045 0.015" pos="0 0 0.033" rgba="0.1 0.3 0.8 1"/>
      <geom class="vehicle" type="capsule" size="0.008" fromto="0 0 0.01  0.0849 -0.0849 0.015"/>
      <geom class="vehicle" type="capsule" size="0.008" fromto="0 0 0.01 -0.0849  0.0849 0.015"/>
      <geom class="vehicle" type="capsule" size="0.008" fromto="0 0 0.01  0.0849  0.0849 0.015"/>
      <geom class="vehicle" type="capsule" size="0.008" fromto="0 0 0.01 -0.0849 -0.0849 0.015"/>
      <site name="thrust1" pos=" 0.0849 -0.0849 0.02" size="0.01"/>
      <site name="thrust2" pos="-0.0849  0.0849 0.02" size="0.01"/>
      <site name="thrust3" pos=" 0.0849  0.0849 0.02" size="0.01"/>
      <site name="thrust4" pos="-0.0849 -0.0849 0.02" size="0.01"/>
      <geom class="vehicle_visual" type="cylinder" size="0.0635 0.002" pos=" 0.0849 -0.0849 0.025" rgba="0.9 0.4 0.1 0.35"/>
      <geom class="vehicle_visual" type="cylinder" size="0.0635 0.002" pos="-0.0849  0.0849 0.025" rgba="0.9 0.4 0.1 0.35"/>
      <geom class="vehicle_visual" type="cylinder" size="0.0635 0.002" pos=" 0.0849  0.0849 0.025" rgba="0.2 0.2 0.2 0.35"/>
      <geom class="vehicle_visual" type="cylinder" size="0.0635 0.002" pos="-0.0849 -0.0849 0.025" rgba="0.2 0.2 0.2 0.35"/>
      <!-- landing gear: 220 mm tall vehicle -->
      <geom class="vehicle" type="capsule" size="0.005" fromto=" 0.06  0.06 -0.01  0.07  0.07 -0.215"/>
      <geom class="vehicle" type="capsule" size="0.005" fromto=" 0.06 -0.06 -0.01  0.07 -0.07 -0.215"/>
      <geom class="vehicle" type="capsule" size="0.005" fromto="-0.06  0.06 -0.01 -0.07  0.07 -0.215"/>
      <geom class="vehicle" type="capsule" size="0.005" fromto="-0.06 -0.06 -0.01 -0.07 -0.07 -0.215"/>
      <!-- D435i-like camera: 0.10 m ahead of O_B, pitched 40 deg down, optical axis forward -->
      <geom class="vehicle_visual" type="box" size="0.0125 0.045 0.0125" pos="0.10 0 -0.02" euler="0 0.698 0" rgba="0.3 0.3 0.32 1"/>
      <camera name="d435i_color" pos="0.112 0 -0.03" xyaxes="0 -1 0 0.642788 0 0.766044" fovy="42.5"/>
      <body name="upper_arm1" pos="0.067000 0.000000 -0.06" euler="0 0 0.000000">
        <joint name="servo1" type="hinge" axis="0 1 0" limited="true" range="-0.5 1.5"
               armature="0.002" damping="0.01"/>
        <inertial pos="0.05 0 0" mass="0.006" diaginertia="1e-7 5e-6 5e-6"/>
        <geom class="arm_visual" type="capsule" size="0.005" fromto="0 0 0 0.1 0 0" rgba="0.2 0.2 0.25 1"/>
        <geom class="arm_visual" type="cylinder" size="0.004 0.015" pos="0.1 0 0" euler="1.5708 0 0"/>
          <body name="rod1a" pos="0.1 0.015 0" zaxis="0.89375 0 0.44856542">
            <joint name="rod1a_ball" type="ball" damping="0.0001"/>
            <inertial pos="0 0 -0.08" mass="0.002" diaginertia="4.3e-6 4.3e-6 1e-8"/>
            <geom class="arm_visual" type="capsule" size="0.003" fromto="0 0 0 0 0 -0.16"/>
          </body>
          <body name="rod1b" pos="0.1 -0.015 0" zaxis="0.89375 0 0.44856542">
            <joint name="rod1b_ball" type="ball" damping="0.0001"/>
            <inertial pos="0 0 -0.08" mass="0.002" diaginertia="4.3e-6 4.3e-6 1e-8"/>
            <geom class="arm_visual" type="capsule" size="0.003" fromto="0 0 0 0 0 -0.16"/>
          </body>
      </body>
      <body name="upper_arm2" pos="-0.033500 0.058024 -0.06" euler="0 0 2.094395">
        <joint name="servo2" type="hinge" axis="0 1 0" limited="true" range="-0.5 1.5"
               armature="0.002" damping="0.01"/>
        <inertial pos="0.05 0 0" mass="0.006" diaginertia="1e-7 5e-6 5e-6"/>
        <geom class="arm_visual" type="capsule" size="0.005" fromto="0 0 0 0.1 0 0" rgba="0.2 0.2 0.25 1"/>
        <geom class="arm_visual" type="cylinder" size="0.004 0.015" pos="0.1 0 0" euler="1.5708 0 0"/>
          <body name="rod2a" pos="0.1 0.015 0" zaxis="0.89375 0 0.44856542">
            <joint name="rod2a_ball" type="ball" damping="0.0001"/>
            <inertial pos="0 0 -0.08" mass="0.002" diaginertia="4.3e-6 4.3e-6 1e-8"/>
            <geom class="arm_visual" type="capsule" size="0.003" fromto="0 0 0 0 0 -0.16"/>
          </body>
          <body name="rod2b" pos="0.1 -0.015 0" zaxis="0.89375 0 0.44856542">
            <joint name="rod2b_ball" type="ball" damping="0.0001"/>
            <inertial pos="0 0 -0.08" mass="0.002" diaginertia="4.3e-6 4.3e-6 1e-8"/>
            <geom class="arm_visual" type="capsule" size="0.003" fromto="0 0 0 0 0 -0.16"/>
          </body>
      </body>
      <body name="upper_arm3" pos="-0.033500 -0.058024 -0.06" euler="0 0 4.188790">
        <joint name="servo3" type="hinge" axis="0 1 0" limited="true" range="-0.5 1.5"
               armature="0.002" damping="0.01"/>
        <inertial pos="0.05 0 0" mass="0.006" diaginertia="1e-7 5e-6 5e-6"/>
        <geom class="arm_visual" type="capsule" size="0.005" fromto="0 0 0 0.1 0 0" rgba="0.2 0.2 0.25 1"/>
        <geom class="arm_visual" type="cylinder" size="0.004 0.015" pos="0.1 0 0" euler="1.5708 0 0"/>
          <body name="rod3a" pos="0.1 0.015 0" zaxis="0.89375 0 0.44856542">
            <joint name="rod3a_ball" type="ball" damping="0.0001"/>
            <inertial pos="0 0 -0.08" mass="0.002" diaginertia="4.3e-6 4.3e-6 1e-8"/>
            <geom class="arm_visual" type="capsule" size="0.003" fromto="0 0 0 0 0 -0.16"/>
          </body>
          <body name="rod3b" pos="0.1 -0.015 0" zaxis="0.89375 0 0.44856542">
            <joint name="rod3b_ball" type="ball" damping="0.0001"/>
            <inertial pos="0 0 -0.08" mass="0.002" diaginertia="4.3e-6 4.3e-6 1e-8"/>
            <geom class="arm_visual" type="capsule" size="0.003" fromto="0 0 0 0 0 -0.16"/>
          </body>
      </body>
    </body>

    <body name="end_effector" pos="0 0 0.103230">
      <freejoint name="ee_free"/>
      <inertial pos="0 0 0" mass="0.012" diaginertia="2.8e-6 2.8e-6 5.4e-6"/>
      <geom class="arm_visual" type="cylinder" size="0.03 0.004" rgba="0.25 0.25 0.3 1"/>
      <geom name="suction_cup" type="cylinder" size="0.018 0.004" pos="0 0 -0.008"
            contype="2" conaffinity="2" friction="1.2 0.01 0.001" rgba="0.1 0.1 0.1 1"/>
      <site name="suction" pos="0 0 -0.012" size="0.004"/>
    </body>
  </worldbody>

  <equality>
    <connect name="close1a" body1="rod1a" body2="end_effector" anchor="0 0 -0.16"/>
    <connect name="close1b" body1="rod1b" body2="end_effector" anchor="0 0 -0.16"/>
    <connect name="close2a" body1="rod2a" body2="end_effector" anchor="0 0 -0.16"/>
    <connect name="close2b" body1="rod2b" body2="end_effector" anchor="0 0 -0.16"/>
    <connect name="close3a" body1="rod3a" body2="end_effector" anchor="0 0 -0.16"/>
    <connect name="close3b" body1="rod3b" body2="end_effector" anchor="0 0 -0.16"/>
  </equality>

  <actuator>
    <general name="thrust1" site="thrust1" gear="0 0 1 0 0 -0.016" ctrllimited="true" ctrlrange="0 12"/>
    <general name="thrust2" site="thrust2" gear="0 0 1 0 0 -0.016" ctrllimited="true" ctrlrange="0 12"/>
    <general name="thrust3" site="thrust3" gear="0 0 1 0 0  0.016" ctrllimited="true" ctrlrange="0 12"/>
    <general name="thrust4" site="thrust4" gear="0 0 1 0 0  0.016" ctrllimited="true" ctrlrange="0 12"/>
    <!-- DYNAMIXEL-like position servos: kp 5 N m/rad, kv 0.2 N m s/rad, 1.5 N m stall torque;
         the simulator adds the velocity feed-forward to ctrl and the 6 rad/s speed limit. -->
    <general name="servo1" joint="servo1" gaintype="fixed" biastype="affine" gainprm="5" biasprm="0 -5 -0.2" forcelimited="true" forcerange="-1.5 1.5"/>
    <general name="servo2" joint="servo2" gaintype="fixed" biastype="affine" gainprm="5" biasprm="0 -5 -0.2" forcelimited="true" forcerange="-1.5 1.5"/>
    <general name="servo3" joint="servo3" gaintype="fixed" biastype="affine" gainprm="5" biasprm="0 -5 -0.2" forcelimited="true" forcerange="-1.5 1.5"/>
  </actuator>

  <sensor>
    <accelerometer name="imu_accel" site="imu"/>
    <gyro name="imu_gyro" site="imu"/>
  </sensor>
</mujoco>
