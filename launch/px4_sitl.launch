<launch>
  <!-- The simulator's stand-in for PX4 on the far end of px4_bridge's MAVLink link (px4:=true of
       grasp_mission.launch and hover_benchmark.launch): PX4 v1.14's attitude and rate loops with
       MC_*RATE_K, answering the simulator's IMU ticks (sim/src/nodes/px4_sitl_node.cpp). -->
  <arg name="platform_file" default="$(find flyaware)/config/platform.yaml"/>
  <arg name="control_file" default="$(find flyaware)/config/control.yaml"/>
  <arg name="bridge_port" default="14540"/>
  <arg name="sitl_port" default="14580"/>
  <arg name="link_delay" default="0.0"/>   <!-- [s] wall: PX4's telemetry to the bridge this late -->
  <arg name="link_loss" default="0.0"/>    <!-- each telemetry frame lost with this probability -->
  <arg name="seed" default="1"/>
  <node name="px4_sitl" pkg="flyaware" type="px4_sitl" output="screen" required="true">
    <param name="platform_file" value="$(arg platform_file)"/>
    <param name="control_file" value="$(arg control_file)"/>
    <param name="url" value="udp://127.0.0.1:$(arg sitl_port)@127.0.0.1:$(arg bridge_port)"/>
    <param name="link_delay_s" value="$(arg link_delay)"/>
    <param name="link_loss" value="$(arg link_loss)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="target_timeout_s" value="15.0"/>  <!-- as rate_controller's in the lockstep launches -->
  </node>
</launch>
