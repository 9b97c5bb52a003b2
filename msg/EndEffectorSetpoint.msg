# Desired end-effector position and velocity for the delta arm (paper Eq. 9 inputs).
# header.frame_id: manipulator
Header header
geometry_msgs/Point position_m         # ^M p_E^des [m]
geometry_msgs/Vector3 velocity_m_s     # ^M v_E^des [m/s]
