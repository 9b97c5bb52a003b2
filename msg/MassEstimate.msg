# Output of the DOBm mass observer (paper Eq. 4) and of grasp detection.
Header header
uint8 FREE=0                    # nothing held
uint8 CONTACT=1                 # force above threshold, not yet held for the hold time
uint8 GRASPED=2                 # grasp confirmed, observer running
uint8 grasp_state
float64 mass_kg                 # m^_o [kg]
float64 mass_stddev_kg          # 1-sigma of m^_o [kg]
geometry_msgs/Vector3 external_force_n   # DOB external force, world frame [N]
geometry_msgs/Vector3 com_offset_m       # estimated ^E p_O correction, end-effector frame [m]
float64 thrust_coefficient      # c_T in use [N/(rad/s)^2]
bool converged                  # within the convergence criteria
bool inputs_valid               # false: NaN or stale input, estimate held
bool rotor_speeds_modelled      # ESC telemetry lost: rotor speeds from the commands sent
float64 thrust_loss_shift_nm    # the rotor torque's shift from the unloaded hover [N m]
string actuator_fault           # "" or a rotor short of thrust (ThrustLossMonitor)
