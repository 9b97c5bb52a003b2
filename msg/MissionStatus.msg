# The mission state machine (launch/grasp_mission.launch): its phase and, after a failure, why.
Header header
string phase            # idle takeoff goto_presense presense approach descend grasp lift hover
                        # transport place release retreat land done abort
float64 phase_time_s    # time in this phase [s]
bool failed             # aborted to hover
string reason           # why it aborted, or what the last phase reported
string object_label     # the pre-sensed object
float64 object_mass_kg  # its pre-sensed mass
