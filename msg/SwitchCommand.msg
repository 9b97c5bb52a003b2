# An on/off command taking effect at header.stamp (sim time in the simulator; zero: on arrival):
# the suction cup (gripper/suction_command) and the in-situ c_T calibration
# (inertia_aggregator/calibrate_thrust_command). The mission stamps it one odometry sample
# ahead, so the receiver switches at the same tick in every run.
Header header
bool on
# True: the sender sends another command, stamped later, before the receiver could act past
# this one's stamp (the mission in lockstep sends its state every odometry sample). A lockstep
# receiver then waits for it, so a command on its way on this connection is never stepped past
# (see SwitchStream in stamped_queue.h).
bool follows
