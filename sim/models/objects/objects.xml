<!--
  The FlyAware object set: the paper's eight test objects and a 400 g iron disc, as uniform
  solids (mass, size and inertia documented with their sources in objects.yaml, which the
  tests check against this file). Each waits in a row on the floor at y = -10 m; a scenario
  moves the one it uses onto the table. Each has an inactive weld to the end effector: the
  suction gripper activates it on contact, with the relative pose taken at that moment.
-->
<mujoco model="objects">
  <default>
    <default class="object">
      <geom contype="3" conaffinity="3" friction="0.9 0.01 0.001" condim="4"/>
    </default>
    <equality solref="0.004 1"/>
  </default>
  <worldbody>
    <body name="solid_plastic_box" pos="-10.00 -10 0.0260">
      <freejoint name="solid_plastic_box_free"/>
      <inertial pos="0 0 0" mass="0.31" diaginertia="1.575833e-04 2.738333e-04 3.022500e-04"/>
      <geom name="solid_plastic_box" class="object" type="box" size="0.0450 0.0300 0.0250" rgba="0.15 0.35 0.85 1"/>
    </body>
    <body name="tissue_box" pos="-9.60 -10 0.0410">
      <freejoint name="tissue_box_free"/>
      <inertial pos="0 0 0" mass="0.12" diaginertia="1.850000e-04 4.250000e-04 4.820000e-04"/>
      <geom name="tissue_box" class="object" type="box" size="0.0950 0.0550 0.0400" rgba="0.95 0.85 0.15 1"/>
    </body>
    <body name="mouse_box" pos="-9.20 -10 0.0310">
      <freejoint name="mouse_box_free"/>
      <inertial pos="0 0 0" mass="0.18" diaginertia="2.040000e-04 4.380000e-04 5.340000e-04"/>
      <geom name="mouse_box" class="object" type="box" size="0.0800 0.0500 0.0300" rgba="0.22 0.22 0.24 1"/>
    </body>
    <body name="cardboard_box" pos="-8.80 -10 0.0360">
      <freejoint name="cardboard_box_free"/>
      <inertial pos="0 0 0" mass="0.095" diaginertia="1.179583e-04 2.169167e-04 2.572917e-04"/>
      <geom name="cardboard_box" class="object" type="box" size="0.0750 0.0500 0.0350" rgba="0.62 0.46 0.30 1"/>
    </body>
    <body name="coffee_can" pos="-8.40 -10 0.0610">
      <freejoint name="coffee_can_free"/>
      <inertial pos="0 0 0" mass="0.219" diaginertia="3.616922e-04 3.616922e-04 1.977844e-04"/>
      <geom name="coffee_can" class="object" type="cylinder" size="0.0425 0.0600" rgba="0.80 0.08 0.08 1"/>
    </body>
    <body name="candy_can" pos="-8.00 -10 0.0510">
      <freejoint name="candy_can_free"/>
      <inertial pos="0 0 0" mass="0.26" diaginertia="3.080729e-04 3.080729e-04 1.828125e-04"/>
      <geom name="candy_can" class="object" type="cylinder" size="0.0375 0.0500" rgba="0.92 0.92 0.90 1"/>
    </body>
    <body name="extinguisher_box" pos="-7.60 -10 0.0910">
      <freejoint name="extinguisher_box_free"/>
      <inertial pos="0 0 0" mass="0.34" diaginertia="1.099333e-03 1.099333e-03 3.626667e-04"/>
      <geom name="extinguisher_box" class="object" type="box" size="0.0400 0.0400 0.0900" rgba="1.00 0.50 0.10 1"/>
    </body>
    <body name="coke_can" pos="-7.20 -10 0.0620">
      <freejoint name="coke_can_free"/>
      <inertial pos="0 0 0" mass="0.355" diaginertia="5.369671e-04 5.369671e-04 1.932975e-04"/>
      <geom name="coke_can" class="object" type="cylinder" size="0.0330 0.0610" rgba="0.75 0.05 0.10 1"/>
    </body>
    <body name="iron_disc_400g" pos="-6.80 -10 0.0050">
      <freejoint name="iron_disc_400g_free"/>
      <inertial pos="0 0 0" mass="0.4" diaginertia="2.045803e-04 2.045803e-04 4.050000e-04"/>
      <geom name="iron_disc_400g" class="object" type="cylinder" size="0.0450 0.0040" rgba="0.50 0.50 0.55 1"/>
    </body>
    <body name="payload_envelope_400g" pos="-6.40 -10 0.1010">
      <freejoint name="payload_envelope_400g_free"/>
      <inertial pos="0 0 0" mass="0.4" diaginertia="2.666667e-03 2.666667e-03 2.666667e-03"/>
      <geom name="payload_envelope_400g" class="object" type="box" size="0.1000 0.1000 0.1000" rgba="0.35 0.65 0.35 1"/>
    </body>
  </worldbody>
  <equality>
    <weld name="suction_solid_plastic_box" body1="end_effector" body2="solid_plastic_box" active="false"/>
    <weld name="suction_tissue_box" body1="end_effector" body2="tissue_box" active="false"/>
    <weld name="suction_mouse_box" body1="end_effector" body2="mouse_box" active="false"/>
    <weld name="suction_cardboard_box" body1="end_effector" body2="cardboard_box" active="false"/>
    <weld name="suction_coffee_can" body1="end_effector" body2="coffee_can" active="false"/>
    <weld name="suction_candy_can" body1="end_effector" body2="candy_can" active="false"/>
    <weld name="suction_extinguisher_box" body1="end_effector" body2="extinguisher_box" active="false"/>
    <weld name="suction_coke_can" body1="end_effector" body2="coke_can" active="false"/>
    <weld name="suction_iron_disc_400g" body1="end_effector" body2="iron_disc_400g" active="false"/>
    <weld name="suction_payload_envelope_400g" body1="end_effector" body2="payload_envelope_400g" active="false"/>
  </equality>
</mujoco>
