# Commanded rotor speeds from the rate controller / mixer.
# In lockstep simulation `tick` echoes the simulator tick this command answers.
Header header
uint64 tick
float64[] speed_rad_s           # [rad/s]
