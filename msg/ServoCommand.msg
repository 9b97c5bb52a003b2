# Delta-arm servo command (paper Eq. 9 outputs), joint order 1..3.
Header header
float64[3] position_rad                # theta^des [rad]
float64[3] velocity_rad_s              # theta_dot^des [rad/s]
