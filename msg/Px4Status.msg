# The px4_bridge's link to PX4 (2 Hz, and on every change of link, arming or mode).
Header header
bool link_alive                   # a HEARTBEAT from PX4 within ~link_timeout_s
bool armed                        # PX4's HEARTBEAT: MAV_MODE_FLAG_SAFETY_ARMED
bool offboard                     # PX4's HEARTBEAT: custom main mode OFFBOARD
uint32 px4_custom_mode
bool gains_known                  # MC_*RATE_K read back from PX4 (needed before any write)
geometry_msgs/Vector3 kk_written  # MC_ROLLRATE_K, MC_PITCHRATE_K, MC_YAWRATE_K as PX4 reports them
geometry_msgs/Vector3 kk_original # as the bridge found them (restored on exit)
uint64 param_writes               # confirmed by PARAM_VALUE
uint64 param_retries
uint64 param_failures             # writes given up
uint64 link_losses
uint64 frames_in
uint64 crc_errors
uint64 unknown_ids
uint64 malformed
string error                      # the latest failure, empty if none
