# FlyAware onboard nodes: every node's parameters with their defaults, units and meaning.
# launch/onboard.launch loads this file into each node's private namespace; launch files pass
# only what they change. The code's defaults are these values (test_onboard_yaml checks the
# estimator's and the mission's). The vehicle's constants (mass, inertia, geometry, the suction
# face) are in config/platform.yaml, the controller gains in config/control.yaml.

flight_controller:
  # hold_position: [x, y, z]      # hover here until the first setpoint [m, world]; unset: where
  #                               # the first odometry sample is
  hold_yaw: 0.0                   # [rad]
  inertia_topic: system_inertia   # SystemInertia giving m_t to the position loop
  wait_for_inertia: false         # lockstep: wait for the SystemInertia of each odometry sample
  wait_for_setpoint: false        # lockstep: wait for the setpoint of each odometry sample
  input_timeout_s: 1.0            # wall seconds a lockstep wait lasts before using the latest
  hover_thrust_estimator: false   # m_t from a PX4-style hover-thrust estimate (Table IV "Baseline")

rate_controller:
  inertia_topic: system_inertia   # SystemInertia giving K_k (Eq. 14) to IAGS
  wait_for_inertia: false         # lockstep: wait for the SystemInertia in use
  target_timeout_s: 1.0           # wall seconds the attitude target of a sample is waited for
  failsafe:                       # SensorFailsafe (README, Sensor faults in flight)
    imu_timeout_s: 0.005          # no valid IMU sample this long: fly on the mocap body rates
    imu_stuck_samples: 5          # this many identical IMU samples in a row: stuck
    odom_stale_s: 0.015           # odometry older: attitude and state dead-reckoned on the IMU
    odom_lost_s: 0.1              # odometry older: position hold on dead reckoning
    odom_descend_s: 1.0           # odometry older: controlled descent
    descent_speed_m_s: 0.3
    odom_latency_warn_s: 0.03     # the odometry lagging the IMU more (LatencyEstimator, on the body rates) ...
    odom_latency_confirm_s: 0.5   # ... this long: reported on rate_controller/status

px4_bridge:                       # onboard.launch px4:=true (src/nodes/px4_bridge_node.cpp)
  url: "udp://:14540@127.0.0.1:14580"  # PX4 SITL's offboard link; on the vehicle (launch arg px4_url)
  #                               # serial:///dev/ttyTHS1:921600 (TELEM2) or /dev/ttyACM0:921600 (USB)
  sysid: 1                        # ours: the vehicle's system
  compid: 191                     # ours: MAV_COMP_ID_ONBOARD_COMPUTER
  target_sysid: 1                 # PX4's MAV_SYS_ID
  target_compid: 1                # MAV_COMP_ID_AUTOPILOT1
  mode: iags                      # iags: K_k written as MC_*RATE_K; px4: PX4 keeps its gains
  setpoint_mode: rates            # rates: our attitude loop, PX4's rate loop; attitude: PX4's own
  #                               # attitude loop (no roll/pitch rate feed-forward in PX4)
  rate_hz: 250.0                  # link polling [Hz]; setpoints go out as they come (100 Hz)
  link_timeout_s: 1.5             # no HEARTBEAT from PX4 this long: link lost (PX4 sends 1 Hz)
  input_timeout_s: 0.5            # arming needs PX4's IMU, our setpoints and the mocap this fresh
  param_timeout_s: 0.3            # wait for PX4's PARAM_VALUE after a PARAM_SET or read [s]
  param_tries: 3                  # sends of one PARAM_SET before it is given up (an error)
  command_timeout_s: 0.5          # wait for a COMMAND_ACK [s] (3 tries)
  kk_threshold: 0.02              # write MC_*RATE_K when K_k moved this much (relative)
  kk_min_period_s: 0.2            # at most one write of a parameter per period [s]
  restore_timeout_s: 3.0          # on exit, how long the original MC_*RATE_K writes may take [s]
  # max_thrust_n: T               # collective thrust sent as 1.0; unset: the mixer's 4 c_T w_max^2
  # esc_order: [0, 1, 2, 3]       # ESC_STATUS index of each mixer rotor (PX4 quad-X order)

delta_arm:
  trajectory: hold                # hold | sweep (Table II's end-effector sweep)
  amplitude_m: 0.05               # sweep amplitude [m]
  speed_m_s: 0.10                 # sweep speed [m/s]
  cycles: 5                       # sweep cycles
  start_time_s: 2.0               # sweep start [s, sim time]

inertia_aggregator:
  # thrust_coefficient: c       # the DOB's starting c_T; unset: platform.yaml's [N/(rad/s)^2]
  # The DOB and grasp detection (paper Sec. III-B).
  grasp_threshold_n: 0.6          # downward external force meaning "holding" [N]
  release_threshold_n: 0.3        # below this the load is gone [N]
  grasp_hold_s: 0.5               # persistence of either [s]
  stale_after_s: 0.05             # older IMU or ESC samples are refused [s]
  esc_fallback: true              # ESC telemetry lost: rotor speeds from the commands (tau_m model)
  # A rotor short of thrust: the rotor torque (from the measured speeds) shifted along one
  # rotor's lever in quiet hover by more than a held object's CoM explains (the mission aborts
  # to a hover with it).
  thrust_loss: true
  thrust_loss_margin_nm: 0.06           # beyond the held object's weight x max_offset [N m]
  thrust_loss_max_offset_m: 0.05        # a held object's CoM this far off the centre line [m]
  thrust_loss_hold_s: 0.3               # quiet hover the shift must persist [s]
  thrust_loss_baseline_time_s: 2.0      # unloaded quiet hover averaged for the baseline [s]
  # The accelerometer through a 2nd-order Butterworth low-pass at the IMU's rate before the
  # 100 Hz observers sample it (PX4's IMU_ACCEL_CUTOFF, 30 Hz): rotor vibration does not alias.
  accel_filter_cutoff_hz: 30.0    # <= 0: off
  accel_filter_rate_hz: 500.0     # the IMU's sample rate [Hz]
  # The rotors' speed governor (beyond the paper): each rotor's measured speed against a tau_m
  # model of the commands sent (motor_command), averaged; rate_controller divides its commands
  # by it (SystemInertia.rotor_speed_scale), so an open-loop ESC on a sagging battery still
  # reaches the speed asked for. Needs the rate controller's motor_command.
  speed_governor: true
  speed_governor_time_constant_s: 0.0294   # tau_m (control.yaml plant) [s]
  speed_governor_averaging_s: 1.0          # the ratio's averaging time constant [s]
  # The mass: DOBm (Eq. 4) from the prior, or its variance-weighted fusion with the prior.
  dobm_gain: 10.0                 # c of Eq. (4); converged after 5 m_a / c [kg/s]
  fuse_prior: true                # fuse the prior and the DOB (else Eq. 4 alone)
  fusion_process_noise_kg2_s: 1.0e-6   # random walk of m_o [kg^2/s]
  fusion_hold_arm_speed_rad_s: 1.5     # the fusion holds while a servo turns faster [rad/s]
  fusion_hold_settle_s: 0.15           # ... and this long after [s]
  adapt_mass: true                # false: keep the pre-sensed prior (Table IV "Pre only")
  use_object_estimate: true       # false: no pre-sensed prior (Table IV "DOBm only")
  no_prior_depth_m: 0.05          # without a prior: a cube of side 2x this below the face [m]
  estimate_com_offset: true       # the object's lateral CoM from the residual rotor torque
  com_offset_settle_s: 0.1        # ... its samples start this long after the grasp [s]
  com_offset_loaded_time_s: 0.2   # ... and average this much quiet hover [s]
  # The payload policy.
  unload_on_release: true         # the payload leaves the system when the release is confirmed
  prior_at_attach: true           # the pre-sensed payload from the mission's "attached" on
  attach_timeout_s: 1.0           # ... dropped if no load shows within this [s]
  unload_at_let_go: true          # after the let-go, a falling load leaves at once
  calibrate_thrust: false         # in-situ c_T calibration from the start (the mission switches it)
  # Inputs.
  wait_for_inputs: false          # lockstep: wait for the IMU, ESC and joint samples of each sample
  input_timeout_s: 1.0            # wall seconds such a wait lasts [s]
  prior_delay_s: 0.0              # > 0: the ObjectEstimate is taken this long after its frame [s]
  # A configured prior (prior_mass_kg > 0), used when no ObjectEstimate comes:
  prior_mass_kg: 0.0              # [kg]; 0: none
  prior_size_m: [0.1, 0.1, 0.1]   # l, w, h [m]
  prior_shape: box                # box | cylinder | sphere

mission:
  presense_position: [1.97, 0.0, 1.61]  # where it hovers to pre-sense [m, world]
  place_position: [8.0, 0.0, 0.75]      # where the object's bottom goes [m, world]
  takeoff_height_m: 1.0
  grasp_offset_m: [0.0, 0.0]            # grasp this far off the top's centre [m]
  cruise_speed_m_s: 1.0
  transport_speed_m_s: 4.0
  max_accel_m_s2: 3.0
  approach_clearance_m: 0.12            # the suction face this far above the top [m]
  descend_speed_m_s: 0.1
  press_depth_m: 0.01                   # the descent's end below the top [m]
  lift_height_m: 0.3
  lift_speed_m_s: 0.3
  touch_force_n: 0.5                    # the table pushes back: the DOB's upward force [N]
  hover_s: 3.0                          # loaded hover before the transport [s]
  transport: true
  land: true
  calibrate_thrust: true                # in-situ c_T on the way to the pre-sensing pose
  settle_s: 2.0                         # hover at the pre-sensing pose before the request [s]
  phase_timeout_s: 20.0                 # [s] beyond each phase's segment
  lockstep: false                       # the simulator's lockstep (repeatable runs)
  presense_wait_s: 0.5                  # lockstep: the answer is taken this long after the request [s]
  presense_timeout_s: 10.0              # [s]
  odometry_gap_s: 0.05                  # a longer odometry gap pauses the mission's clock [s]
  odometry_lost_abort_s: 1.0            # ... and one this long aborts to a hover [s]
  object_lost_s: 0.2                    # no load this long in lift, hover or transport: lost, abort [s]
  release_confirm_s: 1.5                # the let-go unconfirmed this long: abort, clear of the table [s]
  release_lift_m: 0.03                  # at the let-go the cup rises this far off the object [m]
  abort_clearance_m: 0.3                # an abort at a table climbs this far, then hovers [m]
  wait_for_start: false                 # hold the first sample until mission/start
  input_timeout_s: 1.0                  # [s]
  tf_timeout_s: 5.0                     # wall seconds the object's tf frame is waited for [s]

presensing:
  world_frame: world
  prior_service: estimate_physical_prior  # the local knowledge base when absent or failing
  prior_timeout_s: 5.0                    # ... or not answering within this [s] (wall)
  depth_scale: 0.001                      # metres per 16UC1 count
  max_pair_skew_s: 0.02                   # colour and depth stamps at most this apart [s]
  tf_timeout_s: 1.0                       # [s]
  wait_for_new_frame: true                # answer from the first frame at or after the request
  frame_timeout_s: 2.0                    # [s]
  release_camera_when_idle: false         # drop the camera between requests
  mask_server_url: ""                     # a Grounded-SAM-style server; "" = classical only
  mask_server_timeout_s: 3.0              # [s]

physical_prior_server:
  backend: knowledge_base                 # knowledge_base | vlm
