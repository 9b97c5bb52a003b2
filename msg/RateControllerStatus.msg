# Health of the rate loop, published by the rate controller.
Header header
string mode                            # px4 | l1 | dob | iags
geometry_msgs/Vector3 torque_nm        # torque demand [N m]
geometry_msgs/Vector3 K_k_diag         # gain schedule in use [-]
bool saturated                         # mixer saturated this cycle
bool holding                           # invalid input: last good output held
uint32 invalid_inputs                  # count since start
string failsafe                        # "" or what is lost and what flies instead (SensorFailsafe)
