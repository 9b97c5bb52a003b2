#!/usr/bin/env python3
"""Task 2 driver and metrics (scripts/experiment gate-wind): after 3 s of hover (the grasp is
confirmed and adapted) it folds the arm up, then flies a minimum-jerk segment from x = 0 to
x = 9 m through the gate at x = 6 m (opening 40 x 40 cm, centre y = 0, z = 1.2 m) and the wind
region before it, at ~fly_height_m: the height that centres the loaded vehicle (rotor discs
~extent_up_m above the base, the lowest of legs and held object ~extent_down_m below it) in the
opening. Metrics over the flight, against the simulator's truth: pos_rmse_m and vel_rmse_m_s
(vehicle vs reference), att_rmse_rad (attitude vs the attitude target), rate_rmse_rad_s (body
rates vs the target's feed-forward rates), rate_loop_rmse_rad_s (body rates vs the rate loop's
own setpoint omega^des, rate_controller/status: the rate error its PID of Eq. 10 acts on),
gate_contacts (the gate's geoms the vehicle, arm or
object touched, from the simulator's contacts), gate_clearance_m (the smallest margin of the
vehicle's extent to the opening at the crossing: rotor discs ~half_width_m to the posts, the
top to the top bar, the legs or the object's true bottom to the bottom bar) and passed_gate
(crossed, no contact, clearance > 0)."""
import bisect
import math
import time

import numpy as np
import rospy
from flyaware.msg import (AttitudeTarget, EndEffectorSetpoint, RateControllerStatus, SimStatus, SystemInertia,
                          TrajectorySetpoint)
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from probe_util import StallWatch, rotation_matrix, write_json

GATE_X, HALF_OPENING, GATE_Z = 6.0, 0.20, 1.2
LEGS_DOWN_M = 0.22  # the landing legs' lowest point below the base (aerial_manipulator.xml)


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
        self.stalls = StallWatch()
        self.speed = rospy.get_param("~speed_m_s", 1.5)
        self.retract = rospy.get_param("~retract_m", [0.0, 0.0, -0.077])
        self.record = rospy.get_param("~record", "")  # optional time series (JSON) of the errors
        self.fly_z = rospy.get_param("~fly_height_m", GATE_Z)
        self.extent_up = rospy.get_param("~extent_up_m", 0.03)
        self.half_width = rospy.get_param("~half_width_m", 0.1484)
        self.object_height = rospy.get_param("~object_height_m", 0.0)  # true height, for clearance
        self.p0, self.p1 = np.array([0.0, 0.0, self.fly_z]), np.array([9.0, 0.0, self.fly_z])
        self.T = 1.875 * np.linalg.norm(self.p1 - self.p0) / self.speed  # min-jerk, peak speed
        self.now = 0.0
        self.arm_sent = False
        self.truth, self.targets = [], {}
        self.sp_pub = rospy.Publisher("flight/setpoint", TrajectorySetpoint, queue_size=20, tcp_nodelay=True)
        self.arm_pub = rospy.Publisher("arm/setpoint", EndEffectorSetpoint, queue_size=10, latch=True)
        rospy.Subscriber("flight/attitude_target", AttitudeTarget,
                         lambda m: self.targets.__setitem__(m.header.stamp.to_sec(), m), queue_size=1000)
        rospy.Subscriber("ground_truth/odom", Odometry, lambda m: self.truth.append(m), queue_size=1000)
        self.rate_sp = {}  # stamp -> the rate loop's omega^des (body axes)
        rospy.Subscriber("rate_controller/status", RateControllerStatus, lambda m: self.rate_sp.__setitem__(
            m.header.stamp.to_sec(), m.rate_setpoint_rad_s), queue_size=1000)
        self.objects = {}  # stamp -> held object's centre height (ground truth)
        rospy.Subscriber("ground_truth/object_pose", PoseStamped, lambda m: self.objects.__setitem__(
            m.header.stamp.to_sec(), m.pose.position.z), queue_size=1000)
        self.contacts = []  # (stamp, geom) of the gate's geoms touched
        rospy.Subscriber("sim/status", SimStatus, self.on_status, queue_size=1000)
        self.inertia = {}  # stamp -> (m^_t, diag K_k), for the record
        if self.record:
            rospy.Subscriber("system_inertia", SystemInertia, lambda m: self.inertia.__setitem__(
                m.header.stamp.to_sec(), (m.mass_kg, [m.K_k_diag.x, m.K_k_diag.y, m.K_k_diag.z])),
                queue_size=1000)
        rospy.Subscriber("mocap/odom", Odometry, self.on_odom, queue_size=100, tcp_nodelay=True)

    def on_status(self, m):
        for name in m.vehicle_contacts:
            if name.startswith("gate"):
                self.contacts.append((m.header.stamp.to_sec(), name))

    def reference(self, t):
        """Position, velocity, acceleration and jerk of the minimum-jerk segment at sim time t."""
        s = min(1.0, max(0.0, (t - START_S) / self.T))
        inside = 0.0 < s < 1.0
        shape = 10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5
        dshape = (30 * s ** 2 - 60 * s ** 3 + 30 * s ** 4) / self.T if inside else 0.0
        dd = (60 * s - 180 * s ** 2 + 120 * s ** 3) / self.T ** 2 if inside else 0.0
        ddd = (60 - 360 * s + 360 * s ** 2) / self.T ** 3 if inside else 0.0
        d = self.p1 - self.p0
        return self.p0 + d * shape, d * dshape, d * dd, d * ddd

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
        p, v, a, j = self.reference(t)
        sp = TrajectorySetpoint()
        sp.header.stamp = m.header.stamp
        sp.header.frame_id = "world"
        sp.position_m.x, sp.position_m.y, sp.position_m.z = p
        sp.velocity_m_s.x, sp.velocity_m_s.y, sp.velocity_m_s.z = v
        sp.acceleration_m_s2.x, sp.acceleration_m_s2.y, sp.acceleration_m_s2.z = a
        sp.jerk_m_s3.x, sp.jerk_m_s3.y, sp.jerk_m_s3.z = j
        self.sp_pub.publish(sp)
        self.now = t

    def metrics(self, end):
        err = {"pos": [], "vel": [], "att": [], "rate": [], "rate_loop": []}
        series = {"t": [], "pos_err": [], "vel_err": [], "att_err": [], "rate_err": [], "mass_kg": [], "K_k": []}
        stamps = sorted(self.targets)
        inertia_stamps = sorted(self.inertia)
        sp_stamps = sorted(self.rate_sp)
        cross, prev = None, None
        for m in sorted(self.truth, key=lambda m: m.header.stamp.to_sec()):
            t = m.header.stamp.to_sec()
            if t < START_S or t > end:
                continue
            pr, vr, _, _ = self.reference(t)
            p, q = m.pose.pose.position, m.pose.pose.orientation
            v = m.twist.twist.linear  # child (body) frame
            vw = rotation_matrix(q).dot([v.x, v.y, v.z])
            err["pos"].append(np.linalg.norm(np.subtract([p.x, p.y, p.z], pr)))
            err["vel"].append(np.linalg.norm(vw - vr))
            series["t"].append(t)
            series["pos_err"].append(list(np.subtract([p.x, p.y, p.z], pr)))
            series["vel_err"].append(list(vw - vr))
            j = bisect.bisect_right(inertia_stamps, t + 1e-9) - 1
            mass, kk = self.inertia[inertia_stamps[j]] if j >= 0 else (float("nan"), [float("nan")] * 3)
            series["mass_kg"].append(mass)
            series["K_k"].append(kk)
            i = bisect.bisect_right(stamps, t + 1e-9) - 1  # the target in force at t
            if i >= 0:
                tgt = self.targets[stamps[i]]
                o = tgt.orientation
                err["att"].append(quat_angle((q.w, q.x, q.y, q.z), (o.w, o.x, o.y, o.z)))
                w, fr = m.twist.twist.angular, tgt.body_rate
                err["rate"].append(math.sqrt((w.x - fr.x) ** 2 + (w.y - fr.y) ** 2 + (w.z - fr.z) ** 2))
                series["att_err"].append(err["att"][-1])
                series["rate_err"].append([w.x - fr.x, w.y - fr.y, w.z - fr.z])
            else:
                series["att_err"].append(float("nan"))
                series["rate_err"].append([float("nan")] * 3)
            k = bisect.bisect_right(sp_stamps, t + 1e-9) - 1  # the rate setpoint in force at t
            if k >= 0:
                w, sp = m.twist.twist.angular, self.rate_sp[sp_stamps[k]]
                err["rate_loop"].append(math.sqrt((w.x - sp.x) ** 2 + (w.y - sp.y) ** 2 + (w.z - sp.z) ** 2))
            here = (p.x, p.y, p.z, self.objects.get(t, float("nan")))
            if prev is not None and prev[0] < GATE_X <= here[0] and cross is None:
                s = (GATE_X - prev[0]) / max(1e-9, here[0] - prev[0])
                cross = [prev[k] + s * (here[k] - prev[k]) for k in range(4)]
            prev = here
        if self.record:
            write_json(self.record, series)
        return err, cross

    def run(self):
        end = START_S + self.T + 1.0
        while not rospy.is_shutdown() and not (self.truth and self.truth[-1].header.stamp.to_sec() > end + 0.05):
            time.sleep(0.01)  # polling the callbacks' state
        err, cross = self.metrics(end)
        rms = {k: float(math.sqrt(np.mean(np.square(v)))) if v else float("nan") for k, v in err.items()}
        clearance = float("nan")
        if cross is not None:
            bottom = cross[2] - LEGS_DOWN_M
            if self.object_height > 0.0 and math.isfinite(cross[3]):
                bottom = min(bottom, cross[3] - 0.5 * self.object_height)
            clearance = min(HALF_OPENING - self.half_width - abs(cross[1]),         # the posts
                            GATE_Z + HALF_OPENING - (cross[2] + self.extent_up),     # the top bar
                            bottom - (GATE_Z - HALF_OPENING))                        # the bottom bar
        touched = sorted({name for _, name in self.contacts})
        passed = cross is not None and not touched and clearance > 0.0
        out = {"pos_rmse_m": rms["pos"], "vel_rmse_m_s": rms["vel"], "att_rmse_rad": rms["att"],
               "rate_rmse_rad_s": rms["rate"], "rate_loop_rmse_rad_s": rms["rate_loop"], "passed_gate": passed, "gate_clearance_m": clearance,
               "gate_contacts": touched, "first_contact_s": self.contacts[0][0] if self.contacts else None,
               "fly_height_m": self.fly_z, "gate_crossing_m": cross[:3] if cross else None,
               "pos_max_m": float(max(err["pos"])) if err["pos"] else float("nan"),
               "lockstep_stalls": self.stalls.result()}
        write_json(self.output, out)


if __name__ == "__main__":
    rospy.init_node("gate_probe")
    Probe().run()
