# Measured rotor speeds (ESC telemetry), rotor order of the mixer.
Header header
float64[] speed_rad_s           # [rad/s]
