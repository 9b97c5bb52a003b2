# The simulator's fault injection (scripts/experiment faults): the sensor streams due at this
# tick that it did not publish (imu, esc, mocap, camera). Only the lockstep plumbing reads it: a
# node waiting for a stream's samples before t knows that none will come for this tick.
Header header
string[] streams
