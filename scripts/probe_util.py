"""Shared by the experiment probes (run by roslaunch from this directory)."""
import json
import os
import threading
import time

import numpy as np
import rospy
from rosgraph_msgs.msg import Log

# What a node logs when a lockstep wait gave up and it went on with older data (the
# simulator's tick, the rate and flight loops, the mission, pre-sensing's frame and tf), or a
# stamped command reached it after its time.
STALL_MARKS = ("using the latest", "not answered within", "came in late")


class StallWatch:
    """Collects, from /rosout_agg, the lockstep waits that gave up. A run with any is not the
    run its seed stands for: the same seed on an idle machine may give other numbers."""

    def __init__(self):
        self.lock = threading.Lock()
        self.stalls = []
        self.sub = rospy.Subscriber("/rosout_agg", Log, self.on_log, queue_size=100)

    def on_log(self, m):
        if m.level >= Log.WARN and any(k in m.msg for k in STALL_MARKS):
            with self.lock:
                self.stalls.append("%s at %.3f s: %s" % (m.name, m.header.stamp.to_sec(), m.msg))

    def result(self):
        with self.lock:
            return list(self.stalls[:20])


def rotation_matrix(q):
    """The rotation matrix of a unit quaternion message (x, y, z, w)."""
    w, x, y, z = q.w, q.x, q.y, q.z
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def write_json(path, data):
    """Writes data as JSON to path all at once (a temporary file renamed over it): a probe stopped
    while it writes leaves no result rather than half of one."""
    tmp = "%s.%d.part" % (path, os.getpid())
    try:
        with open(tmp, "w") as f:
            json.dump(data, f)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def finish_after(sim_time, end_s, finish, output, margin_s=0.1):
    """Waits until the simulated time (sim_time() [s]) is past end_s + margin_s, so that every
    sample stamped before end_s has arrived, then writes finish()'s dict as JSON to output."""
    while not rospy.is_shutdown():
        if sim_time() >= end_s + margin_s:
            write_json(output, finish())
            return
        time.sleep(0.01)  # polling the clock callbacks' state, not a test wait
