<launch>
  <!-- Everything that runs on the vehicle's Jetson (no simulator): position loop, attitude and
       rate loops with the mixer, the delta arm, the inertia aggregator, pre-sensing (presensing +
       physical_prior_server on the realsense2_camera topics) and, with mission:=true, the grasp
       mission. Topic names follow the real drivers (realsense2_camera; the IMU and odometry
       topics are args: e.g. imu_topic:=mavros/imu/data_raw odom_topic:=mavros/local_position/odom
       or a motion-capture odometry); the simulator publishes the same names. -->
  <arg name="platform_file" default="$(find flyaware)/config/platform.yaml"/>
  <arg name="control_file" default="$(find flyaware)/config/control.yaml"/>
  <arg name="mode" default="iags_dob"/>                   <!-- px4 | l1 | dob | iags | iags_dob (IAGS + DOB, the best by RESULTS.md) -->
  <arg name="inertia_topic" default="system_inertia"/>    <!-- SystemInertia for K_k and m_t (the aggregator's) -->
  <arg name="hold_position" default="[0.0, 0.0, 1.0]"/>
  <arg name="arm_trajectory" default="hold"/>             <!-- hold | sweep -->
  <arg name="arm_start_time" default="2.0"/>
  <arg name="arm_cycles" default="5"/>
  <arg name="imu_topic" default="imu/data_raw"/>
  <arg name="odom_topic" default="mocap/odom"/>
  <arg name="esc_topic" default="esc/rotor_speeds"/>      <!-- the ESC telemetry (rotor speeds) the aggregator reads -->
  <arg name="aggregator" default="true"/>                 <!-- run inertia_aggregator (post-grasp adaptation) -->
  <arg name="prior_mass" default="0.0"/>                  <!-- object prior when no ObjectEstimate comes (0: none) -->
  <arg name="prior_size" default="[0.1, 0.1, 0.1]"/>
  <arg name="prior_shape" default="box"/>
  <arg name="presensing" default="true"/>                 <!-- presensing + physical_prior_server -->
  <arg name="backend" default="knowledge_base"/>          <!-- physical prior: knowledge_base | vlm -->
  <arg name="vlm_base_url" default="https://api.openai.com/v1"/>  <!-- backend vlm: the OpenAI-compatible endpoint -->
  <arg name="vlm_api_key_env" default="OPENAI_API_KEY"/>  <!-- backend vlm: the environment variable holding its key -->
  <arg name="prior_server" default="true"/>               <!-- false: presensing without physical_prior_server -->
  <arg name="respawn" default="false"/>                   <!-- true: the inertia aggregator and presensing respawn when they die (not required) -->
  <arg name="mask_server_url" default=""/>                <!-- a Grounded-SAM-style server, "" = classical -->
  <arg name="mission" default="false"/>                   <!-- run the grasp mission -->
  <!-- In the simulator's lockstep: the flight controller waits for the setpoint of each odometry
       sample (from the mission, or another node that answers every sample) and the mission takes
       the pre-sensing answer at a fixed sim time; the same seed then gives the same run. -->
  <arg name="lockstep" default="false"/>
  <!-- Under the simulator's lockstep (every simulated launch): the inertia aggregator waits for
       the IMU, ESC and joint samples stamped before each odometry sample (they come on other
       connections, so a loaded machine may deliver them after it). Off on the vehicle. -->
  <arg name="sim_lockstep" default="false"/>
  <arg name="aggregator_launch_prefix" default=""/>           <!-- e.g. a start delay (scripts/start_after), for tests -->
  <arg name="release_camera_when_idle" default="false"/>    <!-- presensing drops the camera between requests -->
  <arg name="presensing_launch_prefix" default=""/>           <!-- the same for presensing -->
  <arg name="prior_delay" default="0.0"/>
  <arg name="input_timeout" default="1.0"/>               <!-- wall seconds the loops wait for an input of a sample -->                 <!-- take the ObjectEstimate this long after its frame (lockstep: the mission's presense_wait_s) -->
  <arg name="prompt" default="the red can of coffee beans"/>
  <arg name="thrust_coefficient" default=""/>             <!-- c_T the DOB starts from (calibrated in flight); empty: platform.yaml's -->
  <arg name="prior_at_attach" default="true"/>            <!-- true: from the mission's "attached" until the grasp is confirmed, the pre-sensed payload stands in -->
  <arg name="unload_at_let_go" default="true"/>            <!-- true: once the mission lets go ("attached" off), a load below the release threshold leaves the system at once, not after the detector's 0.5 s -->
  <arg name="integral_mass_handover" default=""/>          <!-- true/false: a mass step takes the weight it explains out of the position loop's z integral (empty: control.yaml) -->
  <arg name="integral_handover_min_step_kg" default=""/>   <!-- [kg]: hand over only once the believed mass moved this far (empty: control.yaml) -->
  <arg name="rate_feedforward" default=""/>                <!-- true/false: the position loop's body-rate feed-forward from the reference jerk (empty: control.yaml's position.rate_feedforward) -->
  <arg name="iags_form" default=""/>                       <!-- paper/px4_param: how K_k enters the rate PID (empty: control.yaml's rate.iags_form) -->
  <arg name="hover_thrust_estimator" default="false"/>     <!-- true: the position loop's mass from a PX4-style hover-thrust estimate (Table IV "Baseline") -->
  <arg name="adapt_mass" default="true"/>                 <!-- false: keep the pre-sensed prior (Table IV "Pre only") -->
  <arg name="use_object_estimate" default="true"/>        <!-- false: no pre-sensed prior (Table IV "DOBm only") -->
  <arg name="fuse_prior" default="true"/>                 <!-- variance-weighted prior + DOB (else Eq. 4 alone) -->
  <arg name="estimate_com_offset" default="true"/>        <!-- lateral object CoM from the residual torque -->

  <!-- px4:=true: a PX4 v1.14 flight controller flies the attitude and rate loops (IAGS through
       MC_*RATE_K): no rate_controller here; px4_bridge links to PX4 over px4_url (serial or UDP,
       flyaware/mavlink/transport.h) and publishes PX4's IMU and ESC telemetry on imu_topic and
       esc_topic. Arm and switch to OFFBOARD with `rostopic pub -1 /px4/offboard std_msgs/Bool true`;
       false lands. README "On the vehicle". -->
  <arg name="px4" default="false"/>
  <arg name="px4_url" default="serial:///dev/ttyTHS1:921600"/>
  <!-- In the simulator (px4_sitl on the link's far end): the bridge's telemetry goes to px4/...,
       the onboard nodes keep the simulator's sensor topics (their lockstep). -->
  <arg name="px4_sim" default="false"/>

  <!-- nodelets:=true: the nodes below run as nodelets in one manager (onboard_manager), their
       messages passed in process; the same parameters, topics and results. -->
  <arg name="nodelets" default="false"/>
  <node if="$(arg nodelets)" name="onboard_manager" pkg="nodelet" type="nodelet" args="manager"
        output="screen" required="true">
    <param name="num_worker_threads" value="8"/>  <!-- a lockstep wait holds a thread each -->
  </node>
  <!-- Every node's parameters with their defaults; the nodes below set only what differs. -->
  <rosparam command="load" file="$(find flyaware)/config/onboard.yaml"/>

  <node name="flight_controller" pkg="$(eval 'nodelet' if nodelets else 'flyaware')" type="$(eval 'nodelet' if nodelets else 'flight_controller')"
        args="$(eval 'load flyaware/flight_controller onboard_manager' if nodelets else '')" output="screen" required="true">
    <param name="platform_file" value="$(arg platform_file)"/>
    <param name="control_file" value="$(arg control_file)"/>
    <param name="inertia_topic" value="$(arg inertia_topic)"/>
    <param name="wait_for_inertia" value="true"/>
    <param name="wait_for_setpoint" value="$(arg lockstep)"/>
    <param name="input_timeout_s" value="$(arg input_timeout)"/>
    <param name="hover_thrust_estimator" value="$(arg hover_thrust_estimator)"/>
    <param if="$(eval arg('rate_feedforward') != '')" name="rate_feedforward" type="bool" value="$(arg rate_feedforward)"/>
    <param if="$(eval arg('integral_mass_handover') != '')" name="integral_mass_handover" type="bool" value="$(arg integral_mass_handover)"/>
    <param if="$(eval arg('integral_handover_min_step_kg') != '')" name="integral_handover_min_step_kg" type="double" value="$(arg integral_handover_min_step_kg)"/>
    <rosparam param="hold_position" subst_value="true">$(arg hold_position)</rosparam>
    <remap from="mocap/odom" to="$(arg odom_topic)"/>
  </node>
  <node if="$(arg px4)" name="px4_bridge" pkg="flyaware" type="px4_bridge" output="screen" required="true">
    <param name="platform_file" value="$(arg platform_file)"/>
    <param name="control_file" value="$(arg control_file)"/>
    <param name="url" value="$(arg px4_url)"/>
    <param name="mode" value="$(arg mode)"/>
    <remap from="imu/data_raw" to="$(eval 'px4/imu/data_raw' if px4_sim else imu_topic)"/>
    <remap from="esc/rotor_speeds" to="$(eval 'px4/esc/rotor_speeds' if px4_sim else esc_topic)"/>
    <remap from="mocap/odom" to="$(arg odom_topic)"/>
    <remap from="system_inertia" to="$(arg inertia_topic)"/>
  </node>
  <node unless="$(arg px4)" name="rate_controller" pkg="$(eval 'nodelet' if nodelets else 'flyaware')" type="$(eval 'nodelet' if nodelets else 'rate_controller')"
        args="$(eval 'load flyaware/rate_controller onboard_manager' if nodelets else '')" output="screen" required="true">
    <param name="platform_file" value="$(arg platform_file)"/>
    <param name="control_file" value="$(arg control_file)"/>
    <param name="mode" value="$(arg mode)"/>
    <param if="$(eval arg('iags_form') != '')" name="iags_form" value="$(arg iags_form)"/>
    <param name="inertia_topic" value="$(arg inertia_topic)"/>
    <param name="wait_for_inertia" value="true"/>
    <param name="target_timeout_s" value="$(arg input_timeout)"/>
    <remap from="imu/data_raw" to="$(arg imu_topic)"/>
    <remap from="mocap/odom" to="$(arg odom_topic)"/>
  </node>
  <node name="delta_arm" pkg="$(eval 'nodelet' if nodelets else 'flyaware')" type="$(eval 'nodelet' if nodelets else 'delta_arm')"
        args="$(eval 'load flyaware/delta_arm onboard_manager' if nodelets else '')" output="screen" required="true">
    <param name="platform_file" value="$(arg platform_file)"/>
    <param name="trajectory" value="$(arg arm_trajectory)"/>
    <param name="start_time_s" value="$(arg arm_start_time)"/>
    <param name="cycles" value="$(arg arm_cycles)"/>
  </node>
  <node if="$(arg aggregator)" name="inertia_aggregator" pkg="$(eval 'nodelet' if nodelets else 'flyaware')" type="$(eval 'nodelet' if nodelets else 'inertia_aggregator')"
        args="$(eval 'load flyaware/inertia_aggregator onboard_manager' if nodelets else '')" output="screen"
        required="$(eval 'false' if respawn else 'true')" respawn="$(arg respawn)"
        launch-prefix="$(arg aggregator_launch_prefix)">
    <param name="platform_file" value="$(arg platform_file)"/>
    <param name="prior_mass_kg" value="$(arg prior_mass)"/>
    <rosparam param="prior_size_m" subst_value="true">$(arg prior_size)</rosparam>
    <param name="prior_shape" value="$(arg prior_shape)"/>
    <param name="fuse_prior" value="$(arg fuse_prior)"/>
    <param name="adapt_mass" value="$(arg adapt_mass)"/>
    <param name="use_object_estimate" value="$(arg use_object_estimate)"/>
    <param if="$(eval arg('thrust_coefficient') != '')" name="thrust_coefficient" type="double" value="$(arg thrust_coefficient)"/>
    <param name="estimate_com_offset" value="$(arg estimate_com_offset)"/>
    <param name="prior_delay_s" value="$(arg prior_delay)"/>
    <param name="prior_at_attach" value="$(arg prior_at_attach)"/>
    <param name="unload_at_let_go" value="$(arg unload_at_let_go)"/>
    <param name="wait_for_inputs" value="$(arg sim_lockstep)"/>
    <param name="input_timeout_s" value="$(arg input_timeout)"/>
    <remap from="imu/data_raw" to="$(arg imu_topic)"/>
    <remap from="mocap/odom" to="$(arg odom_topic)"/>
    <remap from="esc/rotor_speeds" to="$(arg esc_topic)"/>
  </node>
  <include if="$(arg presensing)" file="$(find flyaware)/launch/presensing.launch">
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="backend" value="$(arg backend)"/>
    <arg name="base_url" value="$(arg vlm_base_url)"/>
    <arg name="api_key_env" value="$(arg vlm_api_key_env)"/>
    <arg name="prior_server" value="$(arg prior_server)"/>
    <arg name="respawn" value="$(arg respawn)"/>
    <arg name="mask_server_url" value="$(arg mask_server_url)"/>
    <arg name="launch_prefix" value="$(arg presensing_launch_prefix)"/>
    <arg name="release_camera_when_idle" value="$(arg release_camera_when_idle)"/>
  </include>
  <node if="$(arg mission)" name="mission" pkg="$(eval 'nodelet' if nodelets else 'flyaware')" type="$(eval 'nodelet' if nodelets else 'mission')"
        args="$(eval 'load flyaware/mission onboard_manager' if nodelets else '')" output="screen" required="true">
    <param name="platform_file" value="$(arg platform_file)"/>
    <param name="prompt" value="$(arg prompt)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <remap from="mocap/odom" to="$(arg odom_topic)"/>
  </node>
</launch>
