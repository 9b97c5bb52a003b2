"""Shared by the experiment probes (run by roslaunch from this directory)."""
import json
import time

import rospy


def finish_after(sim_time, end_s, finish, output, margin_s=0.1):
    """Waits until the simulated time (sim_time() [s]) is past end_s + margin_s, so that every
    sample stamped before end_s has arrived, then writes finish()'s dict as JSON to output."""
    while not rospy.is_shutdown():
        if sim_time() >= end_s + margin_s:
            with open(output, "w") as f:
                json.dump(finish(), f)
            return
        time.sleep(0.01)  # polling the clock callbacks' state, not a test wait
