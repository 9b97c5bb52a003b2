# Simulator health and scenario state (evaluation only), published with the ground truth.
Header header
uint64 tick                            # control ticks since start
float64 real_time_factor               # sim time / wall time since start
string render_backend                  # egl | osmesa | none
string attached_object                 # "" when the gripper holds nothing
bool suction_on
geometry_msgs/Vector3 wind_force_n     # world frame [N]
float64 chain_violation_m              # worst parallelogram loop-closure gap [m]
uint32 lockstep_timeouts               # ticks that ran without their motor command
string[] vehicle_contacts              # environment geoms the vehicle (arm, held object) touched since the last status
