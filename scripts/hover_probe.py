#!/usr/bin/env python3
"""Table II metrics from ground truth: position RMSE / max from the hold point and roll RMSE /
max, over [~start_s, ~end_s) of sim time. Writes one JSON object to ~output and exits."""
import math
import time

import rospy
from probe_util import finish_after
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock


def roll_of(q):
    return math.atan2(2.0 * (q.w * q.x + q.y * q.z), 1.0 - 2.0 * (q.x * q.x + q.y * q.y))


class HoverProbe:
    def __init__(self):
        self.output = rospy.get_param("~output")
        self.start = rospy.get_param("~start_s", 3.0)
        self.end = rospy.get_param("~end_s", 13.0)
        self.setpoint = rospy.get_param("~setpoint", [0.0, 0.0, 1.0])
        self.samples = []
        self.now = 0.0
        self.wall0 = None
        rospy.Subscriber("/clock", Clock, self.on_clock, queue_size=100)
        rospy.Subscriber("ground_truth/odom", Odometry, self.on_odom, queue_size=1000)

    def on_clock(self, msg):
        self.now = msg.clock.to_sec()
        if self.wall0 is None and self.now > 0.0:
            self.wall0 = (self.now, time.monotonic())

    def on_odom(self, msg):
        t = msg.header.stamp.to_sec()
        if self.start <= t < self.end:
            p = msg.pose.pose.position
            self.samples.append((t, math.dist((p.x, p.y, p.z), self.setpoint), roll_of(msg.pose.pose.orientation)))

    def finish(self):
        pos = [s[1] for s in self.samples]
        roll = [s[2] for s in self.samples]
        rms = lambda v: math.sqrt(sum(x * x for x in v) / len(v))
        result = {"pos_rmse_m": rms(pos), "pos_max_m": max(pos), "roll_rmse_rad": rms(roll),
                  "roll_max_rad": max(abs(r) for r in roll), "samples": len(self.samples),
                  "rtf": (self.now - self.wall0[0]) / (time.monotonic() - self.wall0[1])}
        return result

    def run(self):
        finish_after(lambda: self.now, self.end, self.finish, self.output)


if __name__ == "__main__":
    rospy.init_node("hover_probe")
    HoverProbe().run()
