# Health of the rate loop, published by the rate controller.
Header header
string mode                            # px4 | l1 | dob | iags
geometry_msgs/Vector3 torque_nm        # torque demand [N m]
geometry_msgs/Vector3 K_k_diag         # gain schedule in use [-]
geometry_msgs/Vector3 rate_setpoint_rad_s  # omega^des, body axes: the attitude loop's output
geometry_msgs/Vector3 rate_rad_s       # omega the loop used (gyro, or mocap in a failsafe)
bool saturated                         # mixer saturated this cycle
bool holding                           # invalid input: last good output held
uint32 invalid_inputs                  # count since start
string failsafe                        # "" or what is lost and what flies instead (SensorFailsafe)
float64 odom_latency_s                 # the odometry's lag behind the IMU [s] (LatencyEstimator); NaN until the motion tells it
