#!/usr/bin/env python3
"""Task 2 driver and metrics (scripts/experiment gate-wind): after 3 s of hover (the grasp is
confirmed and adapted) it folds the arm up, then flies a minimum-jerk segment from x = 0 to
x = 9 m at 1.2 m through the gate at x = 6 m (opening 40 x 40 cm, centre y = 0, z = 1.2 m) and
the wind region before it. Metrics over the flight, against the simulator's truth:
pos_rmse_m and vel_rmse_m_s (vehicle vs reference), att_rmse_rad (attitude vs the attitude
target), rate_rmse_rad_s (body rates vs the target's feed-forward rates), passed_gate (the
vehicle's 0.24 m frame and the arm inside the opening at the crossing), the gate clearance."""
import bisect
import json
import math
import time

import numpy as np
import rospy
from flyaware.msg import AttitudeTarget, EndEffectorSetpoint, TrajectorySetpoint
from nav_msgs.msg import Odometry

GATE_X, HALF_OPENING, GATE_Z, HALF_FRAME = 6.0, 0.20, 1.2, 0.12


def quat_angle(a, b):
    dot = abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3])
    return 2.0 * math.acos(min(1.0, dot))


ARM_AT_S, START_S = 3.0, 4.0  # fold the arm up at 3 s, set off at 4 s (sim time)


class Probe:
    """Answers every odometry sample with the setpoint of its stamp (the flight controller waits
    for it in lockstep) and pairs every ground-truth sample with the attitude target of its
    stamp, so the same seed gives the same numbers."""

    def __init__(self):
        self.output = rospy.get_param("~output")
        self.speed = rospy.get_param("~speed_m_s", 1.5)
        self.retract = rospy.get_param("~retract_m", [0.0, 0.0, -0.077])
        self.p0, self.p1 = np.array([0.0, 0.0, GATE_Z]), np.array([9.0, 0.0, GATE_Z])
        self.T = 1.875 * np.linalg.norm(self.p1 - self.p0) / self.speed  # min-jerk, peak speed
        self.now = 0.0
        self.arm_sent = False
        self.truth, self.targets = [], {}
        self.sp_pub = rospy.Publisher("flight/setpoint", TrajectorySetpoint, queue_size=20, tcp_nodelay=True)
        self.arm_pub = rospy.Publisher("arm/setpoint", EndEffectorSetpoint, queue_size=10, latch=True)
        rospy.Subscriber("flight/attitude_target", AttitudeTarget,
                         lambda m: self.targets.__setitem__(m.header.stamp.to_sec(), m), queue_size=1000)
        rospy.Subscriber("ground_truth/odom", Odometry, lambda m: self.truth.append(m), queue_size=1000)
        rospy.Subscriber("mocap/odom", Odometry, self.on_odom, queue_size=100, tcp_nodelay=True)

    def reference(self, t):
        """Position, velocity, acceleration of the minimum-jerk segment at sim time t."""
        s = min(1.0, max(0.0, (t - START_S) / self.T))
        inside = 0.0 < s < 1.0
        shape = 10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5
        dshape = (30 * s ** 2 - 60 * s ** 3 + 30 * s ** 4) / self.T if inside else 0.0
        dd = (60 * s - 180 * s ** 2 + 120 * s ** 3) / self.T ** 2 if inside else 0.0
        d = self.p1 - self.p0
        return self.p0 + d * shape, d * dshape, d * dd

    def on_odom(self, m):
        t = m.header.stamp.to_sec()
        if not self.arm_sent and t >= ARM_AT_S - 0.5:
            # Stamped with the time it takes effect: the arm node switches at that sample.
            arm = EndEffectorSetpoint()
            arm.header.stamp = rospy.Time.from_sec(ARM_AT_S)
            arm.header.frame_id = "manipulator"
            arm.position_m.x, arm.position_m.y, arm.position_m.z = self.retract
            self.arm_pub.publish(arm)
            self.arm_sent = True
        p, v, a = self.reference(t)
        sp = TrajectorySetpoint()
        sp.header.stamp = m.header.stamp
        sp.header.frame_id = "world"
        sp.position_m.x, sp.position_m.y, sp.position_m.z = p
        sp.velocity_m_s.x, sp.velocity_m_s.y, sp.velocity_m_s.z = v
        sp.acceleration_m_s2.x, sp.acceleration_m_s2.y, sp.acceleration_m_s2.z = a
        self.sp_pub.publish(sp)
        self.now = t

    @staticmethod
    def rot(q):
        w, x, y, z = q.w, q.x, q.y, q.z
        return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])

    def metrics(self, end):
        err = {"pos": [], "vel": [], "att": [], "rate": []}
        stamps = sorted(self.targets)
        cross, prev = None, None
        for m in sorted(self.truth, key=lambda m: m.header.stamp.to_sec()):
            t = m.header.stamp.to_sec()
            if t < START_S or t > end:
                continue
            pr, vr, _ = self.reference(t)
            p, q = m.pose.pose.position, m.pose.pose.orientation
            v = m.twist.twist.linear  # child (body) frame
            vw = self.rot(q).dot([v.x, v.y, v.z])
            err["pos"].append(np.linalg.norm(np.subtract([p.x, p.y, p.z], pr)))
            err["vel"].append(np.linalg.norm(vw - vr))
            i = bisect.bisect_right(stamps, t + 1e-9) - 1  # the target in force at t
            if i >= 0:
                tgt = self.targets[stamps[i]]
                o = tgt.orientation
                err["att"].append(quat_angle((q.w, q.x, q.y, q.z), (o.w, o.x, o.y, o.z)))
                w, fr = m.twist.twist.angular, tgt.body_rate
                err["rate"].append(math.sqrt((w.x - fr.x) ** 2 + (w.y - fr.y) ** 2 + (w.z - fr.z) ** 2))
            here = (p.x, p.y, p.z)
            if prev is not None and prev[0] < GATE_X <= here[0] and cross is None:
                s = (GATE_X - prev[0]) / max(1e-9, here[0] - prev[0])
                cross = [prev[k] + s * (here[k] - prev[k]) for k in range(3)]
            prev = here
        return err, cross

    def run(self):
        end = START_S + self.T + 1.0
        while not rospy.is_shutdown() and not (self.truth and self.truth[-1].header.stamp.to_sec() > end + 0.05):
            time.sleep(0.01)  # polling the callbacks' state
        err, cross = self.metrics(end)
        rms = {k: float(math.sqrt(np.mean(np.square(v)))) if v else float("nan") for k, v in err.items()}
        passed, clearance = False, float("nan")
        if cross is not None:
            dy, dz = abs(cross[1]), abs(cross[2] - GATE_Z)
            clearance = HALF_OPENING - HALF_FRAME - max(dy, dz)
            passed = clearance > 0.0
        out = {"pos_rmse_m": rms["pos"], "vel_rmse_m_s": rms["vel"], "att_rmse_rad": rms["att"],
               "rate_rmse_rad_s": rms["rate"], "passed_gate": passed, "gate_clearance_m": clearance,
               "gate_crossing_m": cross, "pos_max_m": float(max(err["pos"])) if err["pos"] else float("nan")}
        with open(self.output, "w") as f:
            json.dump(out, f)


if __name__ == "__main__":
    rospy.init_node("gate_probe")
    Probe().run()
