<library path="lib/libflyaware_nodelets">
  <class name="flyaware/flight_controller" type="flyaware::nodelets::FlightController" base_class_type="nodelet::Nodelet">
    <description>Position loop: the attitude target and thrust of each odometry sample.</description>
  </class>
  <class name="flyaware/rate_controller" type="flyaware::nodelets::RateController" base_class_type="nodelet::Nodelet">
    <description>Attitude and rate loops with the mixer (IAGS, PX4, L1, DOB): a MotorCommand per IMU sample.</description>
  </class>
  <class name="flyaware/delta_arm" type="flyaware::nodelets::DeltaArm" base_class_type="nodelet::Nodelet">
    <description>The delta arm's inverse kinematics and servo loop.</description>
  </class>
  <class name="flyaware/inertia_aggregator" type="flyaware::nodelets::InertiaAggregator" base_class_type="nodelet::Nodelet">
    <description>The post-grasp estimator: MassEstimate and SystemInertia (K_k).</description>
  </class>
  <class name="flyaware/mission" type="flyaware::nodelets::Mission" base_class_type="nodelet::Nodelet">
    <description>The grasp mission's state machine.</description>
  </class>
  <class name="flyaware/presensing" type="flyaware::nodelets::Presensing" base_class_type="nodelet::Nodelet">
    <description>Pre-sensing: the named object's box, prior and Eq. (3) from the RGB-D camera.</description>
  </class>
  <class name="flyaware/physical_prior_server" type="flyaware::nodelets::PhysicalPriorServer" base_class_type="nodelet::Nodelet">
    <description>The physical-prior service (knowledge base or VLM).</description>
  </class>
  <class name="flyaware/loop_latency" type="flyaware::nodelets::LoopLatency" base_class_type="nodelet::Nodelet">
    <description>Benchmark: the inner loop's latency from an IMU sample to its MotorCommand.</description>
  </class>
</library>
