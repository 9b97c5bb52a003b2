# Flat-output reference for the position loop (the shape of PX4's trajectory_setpoint), world frame.
Header header
geometry_msgs/Point position_m
geometry_msgs/Vector3 velocity_m_s
geometry_msgs/Vector3 acceleration_m_s2
geometry_msgs/Vector3 jerk_m_s3        # the body-rate feed-forward's input (position.rate_feedforward)
float64 yaw_rad
