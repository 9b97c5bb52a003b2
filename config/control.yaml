# FlyAware flight control: position (differential flatness), attitude (SO(3)) and rate loops,
# mixer and the rotational baselines. SI units. PX4 v1.14 defaults where PX4 has the parameter.
mode: iags                 # px4 | l1 | dob | iags (rate-loop variant)
position:
  K_pos: [4.0, 4.0, 3.0]   # paper Table I
  K_vel: [3.5, 3.4, 3.0]   # paper Table I
  K_int: [0.5, 0.5, 1.0]   # integral of the position error (absorbs unmodelled payload weight)
  max_tilt_rad: 0.6
  rate_feedforward: true  # body rates that turn the thrust axis with the reference jerk (flatness)
  integral_mass_handover: true  # a mass step takes the weight it explains out of the z integral
  integral_handover_min_step_kg: 0.0  # ... once the believed mass moved this far [kg] (0: every change)
  # The DOB's lateral force on the system (system_inertia.disturbance_force_n: rotor and body
  # drag, wind) taken out by feed-forward, -k F_xy / m, low-passed (beyond the paper; 0: off).
  disturbance_feedforward: 1.0
  disturbance_cutoff_hz: 5.0
attitude:
  P: [6.5, 6.5, 2.8]       # MC_ROLL_P, MC_PITCH_P, MC_YAW_P
  rate_limit_rad_s: [3.8397, 3.8397, 3.4907]   # 220, 220, 200 deg/s
rate:
  P: [0.15, 0.15, 0.2]     # MC_*RATE_P
  I: [0.2, 0.2, 0.1]       # MC_*RATE_I
  D: [0.003, 0.003, 0.0]   # MC_*RATE_D (on the measured angular acceleration)
  FF: [0.0, 0.0, 0.0]
  K: [1.0, 1.0, 1.0]       # MC_*RATE_K; IAGS multiplies by diag(K_k) on top
  integrator_limit: [0.3, 0.3, 0.3]
  # Normalized torque 1 in N m: the mixer's authority with two rotors at full and two at idle,
  # 2 * 0.0849 m * 11.34 N for roll/pitch and 2 * 0.016 m * 11.34 N for yaw.
  torque_scale_nm: [1.93, 1.93, 0.36]
  # IMU_DGYRO_CUTOFF, the D term's low-pass (PX4's default 30 Hz). At 40 Hz the rate loop's
  # mu-critical phase margin with the paper's bounds is 56 deg, 52 deg at 30 Hz (flyaware margins).
  dgyro_cutoff_hz: 40.0
  gyro_rate_hz: 1000.0     # the IMU's sample rate: alpha of the px4 derivative filter
  # How K_k enters (Eq. 11): paper, the whole PID with its stored integral times K_k; px4_param,
  # K_k times P, I and D as PX4's MC_*RATE_K (new integral increments only, limit on the
  # scaled integral).
  iags_form: paper
  # PX4 v1.14's own handling where ours differs (test_rate_controller checks it against
  # test/data/px4_rate_reference.csv): dt hold | px4_clamp (0.125-20 ms); NaN hold (all axes) |
  # px4_per_axis (the axis 0); derivative per_dt (alpha from each dt) | px4 (alpha from
  # gyro_rate_hz); startup skip_first | px4_zero (the first sample differentiated against 0).
  dt_handling: hold
  nan_handling: hold
  derivative: per_dt
  startup: skip_first
mixer:                      # the simulated airframe (config/sim.yaml motor section)
  arm_xy_m: 0.0849
  torque_coefficient: 2.9074e-8   # (c_T is the vehicle's: platform.yaml)
  min_speed_rad_s: 100.0
  max_speed_rad_s: 2500.0
l1:
  A_s: [-10.0, -10.0, -10.0]
  cutoff1_rad_s: 5.0
  cutoff2_rad_s: 10.0
dob:
  cutoff_rad_s: 15.0
  accel_cutoff_rad_s: 60.0
plant:                      # G_m(s) = K_m / (tau_m s + 1) of Eq. (12) with the loop delay, for
  K_m: 0.994                # the robustness analysis; identified from a chirp in the simulator
  tau_m_s: 0.0294           # (scripts/experiment sysid: K_m 0.994, tau_m 29.4 ms on all axes)
  delay_s: 0.002            # one control tick
