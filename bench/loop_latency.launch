<launch>
  <!-- The inner loop's latency, IMU sample to MotorCommand (bench/loop_latency_node.cpp), with
       the flight and rate controllers as separate processes or (nodelets:=true) as nodelets in one
       manager with the IMU source: `make bench` runs both. Wall time, no simulator. -->
  <arg name="nodelets" default="false"/>
  <arg name="output" default="loop_latency.json"/>
  <arg name="samples" default="10000"/>
  <node if="$(arg nodelets)" name="bench_manager" pkg="nodelet" type="nodelet" args="manager"
        output="screen" required="true">
    <param name="num_worker_threads" value="4"/>
  </node>
  <node name="loop_latency" pkg="$(eval 'nodelet' if nodelets else 'flyaware')"
        type="$(eval 'nodelet' if nodelets else 'loop_latency')"
        args="$(eval 'load flyaware/loop_latency bench_manager' if nodelets else '')" output="screen" required="true">
    <param name="output" value="$(arg output)"/>
    <param name="samples" value="$(arg samples)"/>
    <param name="mode" value="$(eval 'one manager' if nodelets else 'separate processes')"/>
  </node>
  <node name="flight_controller" pkg="$(eval 'nodelet' if nodelets else 'flyaware')"
        type="$(eval 'nodelet' if nodelets else 'flight_controller')"
        args="$(eval 'load flyaware/flight_controller bench_manager' if nodelets else '')" output="screen">
    <param name="platform_file" value="$(find flyaware)/config/platform.yaml"/>
    <rosparam param="hold_position">[0.0, 0.0, 1.0]</rosparam>
  </node>
  <node name="rate_controller" pkg="$(eval 'nodelet' if nodelets else 'flyaware')"
        type="$(eval 'nodelet' if nodelets else 'rate_controller')"
        args="$(eval 'load flyaware/rate_controller bench_manager' if nodelets else '')" output="screen">
    <param name="platform_file" value="$(find flyaware)/config/platform.yaml"/>
  </node>
</launch>
