<launch>
  <!-- Everything that runs on the vehicle's Jetson (no simulator): position loop, attitude and
       rate loops with the mixer, and the delta arm. Topic names follow the simulator, which
       follows the real drivers; remap with the args below for the real vehicle. -->
  <arg name="platform_file" default="$(find flyaware)/config/platform.yaml"/>
  <arg name="control_file" default="$(find flyaware)/config/control.yaml"/>
  <arg name="mode" default="iags"/>                       <!-- px4 | l1 | dob | iags -->
  <arg name="inertia_topic" default="system_inertia"/>    <!-- SystemInertia for K_k and m_t -->
  <arg name="hold_position" default="[0.0, 0.0, 1.0]"/>
  <arg name="arm_trajectory" default="hold"/>             <!-- hold | sweep -->
  <arg name="arm_start_time" default="2.0"/>
  <arg name="arm_cycles" default="5"/>
  <arg name="imu_topic" default="imu/data_raw"/>
  <arg name="odom_topic" default="mocap/odom"/>

  <node name="flight_controller" pkg="flyaware" type="flight_controller" output="screen" required="true">
    <param name="platform_file" value="$(arg platform_file)"/>
    <param name="control_file" value="$(arg control_file)"/>
    <param name="inertia_topic" value="$(arg inertia_topic)"/>
    <rosparam param="hold_position" subst_value="true">$(arg hold_position)</rosparam>
    <remap from="mocap/odom" to="$(arg odom_topic)"/>
  </node>
  <node name="rate_controller" pkg="flyaware" type="rate_controller" output="screen" required="true">
    <param name="platform_file" value="$(arg platform_file)"/>
    <param name="control_file" value="$(arg control_file)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="inertia_topic" value="$(arg inertia_topic)"/>
    <remap from="imu/data_raw" to="$(arg imu_topic)"/>
    <remap from="mocap/odom" to="$(arg odom_topic)"/>
  </node>
  <node name="delta_arm" pkg="flyaware" type="delta_arm" output="screen" required="true">
    <param name="platform_file" value="$(arg platform_file)"/>
    <param name="trajectory" value="$(arg arm_trajectory)"/>
    <param name="start_time_s" value="$(arg arm_start_time)"/>
    <param name="cycles" value="$(arg arm_cycles)"/>
  </node>
</launch>
