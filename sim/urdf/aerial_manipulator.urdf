<?xml version="1.0"?>
<!-- FlyAware aerial manipulator for robot_state_publisher and rviz. The MJCF
     (sim/models/aerial_manipulator.xml) is the physics; this tree is its kinematic picture.
     URDF cannot close a loop, so the end effector hangs from the manipulator frame on three
     prismatic joints ee_x, ee_y, ee_z that the simulator (or the arm node) sets to ^M p_E. -->
<robot name="flyaware_am">
  <material name="dark"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="grey"><color rgba="0.7 0.7 0.72 1"/></material>

  <link name="base_link">
    <visual><geometry><box size="0.10 0.10 0.04"/></geometry><material name="dark"/></visual>
    <visual><origin xyz="0 0 0.015" rpy="0 0 0.7854"/><geometry><box size="0.24 0.016 0.01"/></geometry><material name="dark"/></visual>
    <visual><origin xyz="0 0 0.015" rpy="0 0 -0.7854"/><geometry><box size="0.24 0.016 0.01"/></geometry><material name="dark"/></visual>
  </link>

  <link name="imu_link"/>
  <joint name="imu_joint" type="fixed">
    <parent link="base_link"/><child link="imu_link"/><origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- D435i-like camera: 40 deg pitched down; optical frame per realsense2_camera. -->
  <link name="camera_link">
    <visual><geometry><box size="0.025 0.09 0.025"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="base_link"/><child link="camera_link"/>
    <origin xyz="0.112 0 -0.03" rpy="0 0.698132 0"/>
  </joint>
  <link name="camera_color_optical_frame"/>
  <joint name="camera_optical_joint" type="fixed">
    <parent link="camera_link"/><child link="camera_color_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.570796 0 -1.570796"/>
  </joint>

  <link name="manipulator"/>
  <joint name="manipulator_joint" type="fixed">
    <parent link="base_link"/><child link="manipulator"/><origin xyz="0 0 -0.06" rpy="0 0 0"/>
  </joint>

  <!-- Upper arms: R = 0.067 m, L = 0.100 m, azimuths 0/120/240 deg, theta positive downward. -->
  <link name="upper_arm1"><visual><origin xyz="0.05 0 0"/><geometry><box size="0.1 0.01 0.01"/></geometry><material name="grey"/></visual></link>
  <link name="upper_arm2"><visual><origin xyz="0.05 0 0"/><geometry><box size="0.1 0.01 0.01"/></geometry><material name="grey"/></visual></link>
  <link name="upper_arm3"><visual><origin xyz="0.05 0 0"/><geometry><box size="0.1 0.01 0.01"/></geometry><material name="grey"/></visual></link>
  <joint name="servo1" type="revolute">
    <parent link="manipulator"/><child link="upper_arm1"/>
    <origin xyz="0.067 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="1.5" effort="1.5" velocity="6.0"/>
  </joint>
  <joint name="servo2" type="revolute">
    <parent link="manipulator"/><child link="upper_arm2"/>
    <origin xyz="-0.0335 0.058024 0" rpy="0 0 2.094395"/><axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="1.5" effort="1.5" velocity="6.0"/>
  </joint>
  <joint name="servo3" type="revolute">
    <parent link="manipulator"/><child link="upper_arm3"/>
    <origin xyz="-0.0335 -0.058024 0" rpy="0 0 4.188790"/><axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="1.5" effort="1.5" velocity="6.0"/>
  </joint>

  <link name="ee_x_link"/>
  <link name="ee_y_link"/>
  <link name="end_effector">
    <visual><geometry><cylinder radius="0.03" length="0.008"/></geometry><material name="grey"/></visual>
  </link>
  <joint name="ee_x" type="prismatic">
    <parent link="manipulator"/><child link="ee_x_link"/><axis xyz="1 0 0"/>
    <limit lower="-0.3" upper="0.3" effort="10" velocity="10"/>
  </joint>
  <joint name="ee_y" type="prismatic">
    <parent link="ee_x_link"/><child link="ee_y_link"/><axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="0.3" effort="10" velocity="10"/>
  </joint>
  <joint name="ee_z" type="prismatic">
    <parent link="ee_y_link"/><child link="end_effector"/><axis xyz="0 0 1"/>
    <limit lower="-0.4" upper="0.1" effort="10" velocity="10"/>
  </joint>
</robot>
