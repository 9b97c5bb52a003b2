# Thrust and attitude setpoint from the position loop (the shape of mavros_msgs/AttitudeTarget).
Header header
geometry_msgs/Quaternion orientation   # desired attitude, world frame
geometry_msgs/Vector3 body_rate        # feed-forward body rates [rad/s]
float64 thrust_n                       # collective thrust [N]
