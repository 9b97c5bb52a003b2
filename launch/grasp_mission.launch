<launch>
  <!-- The main job: the simulator, everything onboard, pre-sensing and the grasp mission
       (take off, pre-sense from the prompt, grasp, lift, transport, place, land). -->
  <arg name="fidelity" default=""/>  <!-- false: the ideal simulator, none of sim.yaml's fidelity effects -->
  <arg name="object" default="coffee_can"/>
  <arg name="prompt" default="the red can of coffee beans"/>
  <arg name="mode" default="iags_dob"/>
  <arg name="seed" default="1"/>
  <arg name="transport" default="true"/>
  <arg name="land" default="true"/>
  <arg name="hover_s" default="3.0"/>
  <arg name="transport_speed" default="4.0"/>
  <arg name="presense_position" default="[1.97, 0.0, 1.61]"/>
  <arg name="place_position" default="[8.0, 0.0, 0.75]"/>
  <arg name="initial_position" default="[0.0, 0.0, 1.0]"/>
  <arg name="rviz" default="false"/>
  <arg name="nodelets" default="false"/>                  <!-- the onboard nodes as nodelets in one manager -->
  <arg name="backend" default="knowledge_base"/>
  <arg name="vlm_base_url" default="https://api.openai.com/v1"/>
  <arg name="vlm_api_key_env" default="OPENAI_API_KEY"/>
  <arg name="prior_server" default="true"/>               <!-- false: no physical_prior_server (a fault case) -->
  <arg name="presensing" default="true"/>                 <!-- false: presensing and physical_prior_server run elsewhere on the master (soak_services.launch) -->
  <arg name="respawn" default="false"/>                   <!-- true: the inertia aggregator and presensing respawn when they die -->
  <arg name="kill_node" default=""/>                      <!-- the probe kills this node (SIGKILL) at kill_at (a fault case) -->
  <arg name="kill_at" default="-1"/>
  <arg name="grasp_offset" default="[0.0, 0.0]"/>          <!-- grasp this far off the top's centre [m] -->
  <arg name="estimate_com_offset" default="true"/>
  <arg name="fuse_prior" default="true"/>
  <arg name="adapt_mass" default="true"/>
  <arg name="hover_thrust_estimator" default="false"/>
  <arg name="prior_at_attach" default="true"/>           <!-- true: the pre-sensed payload from the touch until the grasp is confirmed -->
  <arg name="unload_at_let_go" default="true"/>           <!-- true: once the mission lets go, a load below the release threshold leaves the system at once (not after 0.5 s) -->
  <arg name="integral_mass_handover" default=""/>         <!-- true/false: override control.yaml's position.integral_mass_handover -->
  <arg name="integral_handover_min_step_kg" default=""/>  <!-- [kg]: override control.yaml's position.integral_handover_min_step_kg -->
  <arg name="rate_feedforward" default=""/>               <!-- true/false: override control.yaml's position.rate_feedforward -->
  <arg name="iags_form" default=""/>                      <!-- paper/px4_param: override control.yaml's rate.iags_form -->
  <arg name="use_object_estimate" default="true"/>
  <arg name="object_offset" default="[0.0, 0.0]"/>         <!-- move the object on its table [m] -->
  <arg name="thrust_coefficient" default=""/>             <!-- the aggregator's starting c_T; empty: platform.yaml's -->
  <arg name="calibrate_thrust" default="true"/>           <!-- in-situ c_T calibration before the grasp -->
  <arg name="bag" default=""/>                            <!-- a path: record every topic to this rosbag -->
  <arg name="output" default=""/>                         <!-- a JSON path: run the metrics probe -->
  <arg name="record" default=""/>                         <!-- a JSON path for the probe's time series -->
  <arg name="resources" default="false"/>                 <!-- the probe samples every node's RSS, fds, threads (the soak) -->
  <arg name="object_height" default="0.12"/>
  <arg name="timeout" default="120.0"/>
  <arg name="faults" default=""/>                         <!-- faults the simulator injects (FAULT@START[:DURATION][=VALUE],...) -->
  <arg name="observe_until" default="-1"/>                <!-- s: the probe watches until this sim time even after the mission ended -->
  <arg name="fault_start" default="-1"/>                  <!-- s: the probe measures the fault's effect from here (scripts/experiment faults) -->

  <arg name="aggregator_start_delay" default="0"/>  <!-- s: start the inertia aggregator this late (the repeatability test) -->
  <arg name="release_camera_when_idle" default="true"/>  <!-- no frame rendered after pre-sensing unless someone else (rviz) listens -->
  <arg name="presensing_start_delay" default="0"/>  <!-- s: the same for presensing -->
  <!-- s: the mission reads the joint states through a relay started this late, a connection
       that comes up after the rest (the repeatability test); empty: directly -->
  <arg name="mission_joint_relay_start_delay" default=""/>
  <!-- px4:=true: fly through the MAVLink path: px4_bridge to px4_sitl (PX4 v1.14's attitude and
       rate loops, IAGS as MC_*RATE_K) on UDP instead of rate_controller (README, On the vehicle) -->
  <arg name="px4" default="false"/>
  <arg name="px4_bridge_port" default="14540"/>
  <arg name="px4_sitl_port" default="14580"/>
  <arg name="px4_link_delay" default="0.0"/>
  <arg name="px4_link_loss" default="0.0"/>
  <include file="$(find flyaware)/launch/sim.launch">
    <arg name="fidelity" value="$(arg fidelity)"/>
    <arg name="scene" value="scene_table.xml"/>
    <arg name="object" value="$(arg object)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="camera" value="true"/>
    <arg name="lockstep_servo" value="true"/>
    <arg name="initial_position" value="$(arg initial_position)"/>
    <arg name="initial_rotor_speed" value="1460.0"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="object_offset" value="$(arg object_offset)"/>
    <arg name="lockstep_timeout" value="20.0"/>
    <arg name="faults" value="$(arg faults)"/>
  </include>
  <include if="$(arg px4)" file="$(find flyaware)/launch/px4_sitl.launch">
    <arg name="bridge_port" value="$(arg px4_bridge_port)"/>
    <arg name="sitl_port" value="$(arg px4_sitl_port)"/>
    <arg name="link_delay" value="$(arg px4_link_delay)"/>
    <arg name="link_loss" value="$(arg px4_link_loss)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <include file="$(find flyaware)/launch/onboard.launch">
    <arg name="px4" value="$(arg px4)"/>
    <arg name="px4_sim" value="true"/>
    <arg name="px4_url" value="udp://127.0.0.1:$(arg px4_bridge_port)@127.0.0.1:$(arg px4_sitl_port)"/>
    <arg name="sim_lockstep" value="true"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="aggregator_launch_prefix" value="$(find flyaware)/scripts/start_after $(arg aggregator_start_delay)"/>
    <arg name="presensing_launch_prefix" value="$(find flyaware)/scripts/start_after $(arg presensing_start_delay)"/>
    <arg name="release_camera_when_idle" value="$(arg release_camera_when_idle)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="hold_position" value="$(arg initial_position)"/>
    <arg name="estimate_com_offset" value="$(arg estimate_com_offset)"/>
    <arg name="fuse_prior" value="$(arg fuse_prior)"/>
    <arg name="adapt_mass" value="$(arg adapt_mass)"/>
    <arg name="hover_thrust_estimator" value="$(arg hover_thrust_estimator)"/>
    <arg name="rate_feedforward" value="$(arg rate_feedforward)"/>
    <arg name="iags_form" value="$(arg iags_form)"/>
    <arg name="integral_mass_handover" value="$(arg integral_mass_handover)"/>
    <arg name="integral_handover_min_step_kg" value="$(arg integral_handover_min_step_kg)"/>
    <arg name="prior_at_attach" value="$(arg prior_at_attach)"/>
    <arg name="unload_at_let_go" value="$(arg unload_at_let_go)"/>
    <arg name="use_object_estimate" value="$(arg use_object_estimate)"/>
    <arg name="thrust_coefficient" value="$(arg thrust_coefficient)"/>
    <arg name="backend" value="$(arg backend)"/>
    <arg name="vlm_base_url" value="$(arg vlm_base_url)"/>
    <arg name="vlm_api_key_env" value="$(arg vlm_api_key_env)"/>
    <arg name="prior_server" value="$(arg prior_server)"/>
    <arg name="presensing" value="$(arg presensing)"/>
    <arg name="respawn" value="$(arg respawn)"/>
    <arg name="lockstep" value="true"/>
    <!-- The ObjectEstimate is taken this long after its frame: past the mission's presense_wait_s
         (0.5 s, where it holds the simulator for the answer), with a second of slack for its
         copy on the aggregator's connection on a loaded machine (the grasp is seconds later). -->
    <arg name="prior_delay" value="1.5"/>
    <arg name="input_timeout" value="15.0"/>              <!-- the mission holds the simulator while pre-sensing finishes -->
  </include>
  <node name="mission" pkg="$(eval 'nodelet' if nodelets else 'flyaware')" type="$(eval 'nodelet' if nodelets else 'mission')"
        args="$(eval 'load flyaware/mission onboard_manager' if nodelets else '')" output="screen" required="true">
    <param name="platform_file" value="$(find flyaware)/config/platform.yaml"/>
    <param name="prompt" value="$(arg prompt)"/>
    <rosparam param="presense_position" subst_value="true">$(arg presense_position)</rosparam>
    <rosparam param="place_position" subst_value="true">$(arg place_position)</rosparam>
    <param name="takeoff_height_m" value="0.3"/>
    <param name="transport" value="$(arg transport)"/>
    <param name="land" value="$(arg land)"/>
    <param name="hover_s" value="$(arg hover_s)"/>
    <param name="transport_speed_m_s" value="$(arg transport_speed)"/>
    <rosparam param="grasp_offset_m" subst_value="true">$(arg grasp_offset)</rosparam>
    <param name="calibrate_thrust" value="$(arg calibrate_thrust)"/>
    <param name="lockstep" value="true"/>
    <param name="wait_for_start" value="$(eval output != '')"/>  <!-- the probe starts it -->
    <remap if="$(eval mission_joint_relay_start_delay != '')" from="joint_states" to="joint_states_relayed"/>
  </node>
  <node if="$(eval mission_joint_relay_start_delay != '')" name="mission_joint_relay" pkg="topic_tools"
        type="relay" args="joint_states joint_states_relayed"
        launch-prefix="$(find flyaware)/scripts/start_after $(arg mission_joint_relay_start_delay)"/>
  <node if="$(eval output != '')" name="mission_probe" pkg="flyaware" type="mission_probe.py" output="screen" required="true">
    <param name="output" value="$(arg output)"/>
    <param name="timeout_s" value="$(arg timeout)"/>
    <param name="object_height_m" value="$(arg object_height)"/>
    <param name="record" value="$(arg record)"/>
    <param name="resources" value="$(arg resources)"/>
    <param name="fault_start_s" value="$(arg fault_start)"/>
    <param name="object" value="$(arg object)"/>
    <param name="observe_until_s" value="$(arg observe_until)"/>
    <param name="kill_node" value="$(arg kill_node)"/>
    <param name="kill_at_s" value="$(arg kill_at)"/>
    <rosparam param="place_position" subst_value="true">$(arg place_position)</rosparam>
  </node>
  <node if="$(eval bag != '')" name="rosbag_record" pkg="rosbag" type="record" args="-a -O $(arg bag)"/>
</launch>
