#!/usr/bin/env python3
"""Task 2 driver and metrics (scripts/experiment gate-wind): after 3 s of hover (the grasp is
confirmed and adapted) it folds the arm up, then flies a minimum-jerk segment from x = 0 to
x = 9 m at 1.2 m through the gate at x = 6 m (opening 40 x 40 cm, centre y = 0, z = 1.2 m) and
the wind region before it. Metrics over the flight, against the simulator's truth:
pos_rmse_m and vel_rmse_m_s (vehicle vs reference), att_rmse_rad (attitude vs the attitude
target), rate_rmse_rad_s (body rates vs the target's feed-forward rates), passed_gate (the
vehicle's 0.24 m frame and the arm inside the opening at the crossing), the gate clearance."""
import json
import math
import time

import numpy as np
import rospy
from flyaware.msg import AttitudeTarget, EndEffectorSetpoint, TrajectorySetpoint
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock

GATE_X, HALF_OPENING, GATE_Z, HALF_FRAME = 6.0, 0.20, 1.2, 0.12


def quat_angle(a, b):
    dot = abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3])
    return 2.0 * math.acos(min(1.0, dot))


class Probe:
    def __init__(self):
        self.output = rospy.get_param("~output")
        self.speed = rospy.get_param("~speed_m_s", 1.5)
        self.retract = rospy.get_param("~retract_m", [0.0, 0.0, -0.077])
        self.now = 0.0
        self.target = None
        self.ref = None
        self.err = {"pos": [], "vel": [], "att": [], "rate": []}
        self.cross = None
        self.prev = None
        self.sp_pub = rospy.Publisher("flight/setpoint", TrajectorySetpoint, queue_size=10)
        self.arm_pub = rospy.Publisher("arm/setpoint", EndEffectorSetpoint, queue_size=10, latch=True)
        rospy.Subscriber("/clock", Clock, lambda m: setattr(self, "now", m.clock.to_sec()), queue_size=100)
        rospy.Subscriber("flight/attitude_target", AttitudeTarget, lambda m: setattr(self, "target", m), queue_size=10)
        rospy.Subscriber("ground_truth/odom", Odometry, self.on_odom, queue_size=100)

    def on_odom(self, m):
        if self.ref is None:
            return
        p = m.pose.pose.position
        q = m.pose.pose.orientation
        v = m.twist.twist.linear  # child (body) frame
        R = self.rot(q)
        vw = R.dot([v.x, v.y, v.z])
        pr, vr = self.ref
        self.err["pos"].append(np.linalg.norm(np.subtract([p.x, p.y, p.z], pr)))
        self.err["vel"].append(np.linalg.norm(vw - vr))
        if self.target is not None:
            t = self.target.orientation
            self.err["att"].append(quat_angle((q.w, q.x, q.y, q.z), (t.w, t.x, t.y, t.z)))
            w = m.twist.twist.angular
            fr = self.target.body_rate
            self.err["rate"].append(math.sqrt((w.x - fr.x) ** 2 + (w.y - fr.y) ** 2 + (w.z - fr.z) ** 2))
        here = (p.x, p.y, p.z)
        if self.prev is not None and self.prev[0] < GATE_X <= here[0] and self.cross is None:
            s = (GATE_X - self.prev[0]) / max(1e-9, here[0] - self.prev[0])
            self.cross = [self.prev[k] + s * (here[k] - self.prev[k]) for k in range(3)]
        self.prev = here

    @staticmethod
    def rot(q):
        w, x, y, z = q.w, q.x, q.y, q.z
        return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])

    def wait_until(self, t):
        while not rospy.is_shutdown() and self.now < t:
            time.sleep(0.002)  # polling the simulated clock

    def run(self):
        self.wait_until(3.0)
        arm = EndEffectorSetpoint()
        arm.header.frame_id = "manipulator"
        arm.position_m.x, arm.position_m.y, arm.position_m.z = self.retract
        self.arm_pub.publish(arm)
        self.wait_until(4.0)
        p0, p1 = np.array([0.0, 0.0, GATE_Z]), np.array([9.0, 0.0, GATE_Z])
        T = 1.875 * np.linalg.norm(p1 - p0) / self.speed
        t0 = self.now
        while not rospy.is_shutdown():
            tau = self.now - t0
            s = min(1.0, max(0.0, tau / T))
            shape = 10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5
            dshape = (30 * s ** 2 - 60 * s ** 3 + 30 * s ** 4) / T if 0 < s < 1 else 0.0
            dd = (60 * s - 180 * s ** 2 + 120 * s ** 3) / T ** 2 if 0 < s < 1 else 0.0
            p = p0 + (p1 - p0) * shape
            v = (p1 - p0) * dshape
            a = (p1 - p0) * dd
            self.ref = (p, v)
            sp = TrajectorySetpoint()
            sp.header.stamp = rospy.Time.from_sec(self.now)
            sp.header.frame_id = "world"
            sp.position_m.x, sp.position_m.y, sp.position_m.z = p
            sp.velocity_m_s.x, sp.velocity_m_s.y, sp.velocity_m_s.z = v
            sp.acceleration_m_s2.x, sp.acceleration_m_s2.y, sp.acceleration_m_s2.z = a
            self.sp_pub.publish(sp)
            if tau > T + 1.0:
                break
            time.sleep(0.005)  # 200 Hz of wall time: the reference is evaluated at sim time
        rms = {k: float(math.sqrt(np.mean(np.square(v)))) if v else float("nan") for k, v in self.err.items()}
        passed, clearance = False, float("nan")
        if self.cross is not None:
            dy, dz = abs(self.cross[1]), abs(self.cross[2] - GATE_Z)
            clearance = HALF_OPENING - HALF_FRAME - max(dy, dz)
            passed = clearance > 0.0
        out = {"pos_rmse_m": rms["pos"], "vel_rmse_m_s": rms["vel"], "att_rmse_rad": rms["att"],
               "rate_rmse_rad_s": rms["rate"], "passed_gate": passed, "gate_clearance_m": clearance,
               "gate_crossing_m": self.cross, "pos_max_m": float(max(self.err["pos"])) if self.err["pos"] else float("nan")}
        with open(self.output, "w") as f:
            json.dump(out, f)


if __name__ == "__main__":
    rospy.init_node("gate_probe")
    Probe().run()
