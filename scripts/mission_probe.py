#!/usr/bin/env python3
"""Grasp-mission metrics against the simulator's ground truth (scripts/experiment inertia and
pick-place). It waits for the mission to end (done or abort), then writes:
- Table III: `presensing` and `final` relative errors of the system's m_t, c_t, J_t principal
  moments (presensing: the first SystemInertia after the grasp is confirmed, built on the
  pre-sensed prior; final: the last), `estimate_ready_s` (the ObjectEstimate after start),
  `convergence_s` after contact (the paper's criteria: mass 4 %, MoI 20 %, CoM 2 mm, entered and
  kept), contact being the moment the suction cup takes hold (simulator truth), and the same
  after lift-off (the object leaves the table);
- Task 1: `success` (mission done, the object released within 5 cm of the place target on the
  drop table), `pos_rmse_m` (vehicle against the reference, take-off to end), the place error."""
import math

import numpy as np
import rospy
from flyaware.msg import AttitudeTarget, MassEstimate, MissionStatus, ObjectEstimate, SimStatus, SystemInertia, TrajectorySetpoint
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock


def principal(msg):
    return np.linalg.eigvalsh(np.array(msg.inertia_kg_m2).reshape(3, 3))


class Probe:
    def __init__(self):
        self.output = rospy.get_param("~output")
        self.timeout = rospy.get_param("~timeout_s", 120.0)
        self.place = np.array(rospy.get_param("~place_position", [8.0, 0.0, 0.75]))
        self.object_h = rospy.get_param("~object_height_m", 0.1)
        self.record = rospy.get_param("~record", "")  # a JSON path for the time series (plots)
        self.track = []  # (t, position, reference)
        self.now = 0.0
        self.est, self.truth = {}, {}
        self.status = None
        self.estimate_ready = None
        self.estimate = None
        self.contact = None
        self.first_grasped = None
        self.ref = None
        self.sq, self.n = 0.0, 0
        self.pos_max, self.att_sq, self.att_n, self.att_max = 0.0, 0.0, 0, 0.0
        self.att_target = None
        self.object_pose = None
        self.attached = ""
        self.rest_z = None
        self.release_t = None  # Table III ends where transport or the release begins
        self.liftoff = None
        rospy.Subscriber("/clock", Clock, self.on_clock, queue_size=100)
        rospy.Subscriber("system_inertia", SystemInertia, self.on_est, queue_size=1000)
        rospy.Subscriber("ground_truth/system_inertia", SystemInertia,
                         lambda m: self.truth.__setitem__(m.header.stamp.to_sec(), m), queue_size=1000)
        rospy.Subscriber("mission/status", MissionStatus, self.on_status, queue_size=10)
        rospy.Subscriber("object_estimate", ObjectEstimate, self.on_object, queue_size=10)
        self.c_T = None
        self.true_c_T = rospy.get_param("~true_thrust_coefficient", 1.81712e-6)  # config/sim.yaml
        rospy.Subscriber("mass_estimate", MassEstimate, lambda m: setattr(self, "c_T", m.thrust_coefficient), queue_size=10)
        rospy.Subscriber("sim/status", SimStatus, self.on_sim, queue_size=100)
        rospy.Subscriber("flight/setpoint", TrajectorySetpoint, lambda m: setattr(self, "ref", m), queue_size=10)
        rospy.Subscriber("ground_truth/odom", Odometry, self.on_odom, queue_size=100)
        rospy.Subscriber("flight/attitude_target", AttitudeTarget, lambda m: setattr(self, "att_target", m), queue_size=10)
        rospy.Subscriber("ground_truth/object_pose", PoseStamped, self.on_object_pose, queue_size=100)

    def on_status(self, m):
        self.status = m
        # Table III's window (grasp, lift, hover) ends where transport (or the release) begins:
        # a 4 m/s transport swings the held object on its compliant cup, which no rigid model sees.
        if m.phase in ("transport", "release") and self.release_t is None:
            self.release_t = m.header.stamp.to_sec()

    def on_clock(self, m):
        self.now = m.clock.to_sec()

    def on_est(self, m):
        s = m.header.stamp.to_sec()
        self.est[s] = m
        if self.first_grasped is None and m.stage in (SystemInertia.GRASPED, SystemInertia.ADAPTED):
            self.first_grasped = s

    def on_object(self, m):
        if m.found and self.estimate_ready is None:
            self.estimate_ready = self.now
            self.estimate = m

    def on_sim(self, m):
        if m.attached_object and self.contact is None:
            self.contact = m.header.stamp.to_sec()
        self.attached = m.attached_object

    def on_object_pose(self, m):
        # Lift-off: the held object leaves the table (the whole load is on the vehicle).
        z = m.pose.position.z
        if self.rest_z is None:
            self.rest_z = z
        if self.liftoff is None and self.attached and z > self.rest_z + 0.002:
            self.liftoff = m.header.stamp.to_sec()
        self.object_pose = m.pose.position

    def on_odom(self, m):
        if self.ref is None or self.status is None or self.status.phase in ("idle", "done", "abort"):
            return
        p = m.pose.pose.position
        r = self.ref.position_m
        e2 = (p.x - r.x) ** 2 + (p.y - r.y) ** 2 + (p.z - r.z) ** 2
        self.sq += e2
        self.n += 1
        self.pos_max = max(self.pos_max, math.sqrt(e2))
        if self.att_target is not None:
            q, t = m.pose.pose.orientation, self.att_target.orientation
            dot = abs(q.w * t.w + q.x * t.x + q.y * t.y + q.z * t.z)
            a = 2.0 * math.acos(min(1.0, dot))
            self.att_sq += a * a
            self.att_n += 1
            self.att_max = max(self.att_max, a)
        if self.record and self.n % 5 == 0:
            self.track.append((m.header.stamp.to_sec(), [p.x, p.y, p.z], [r.x, r.y, r.z], self.status.phase))

    def errors(self, stamp):
        e = self.est[stamp]
        t = self.truth.get(stamp)
        if t is None:
            t = self.truth[min(self.truth, key=lambda s: abs(s - stamp))]
        mass = (e.mass_kg - t.mass_kg) / t.mass_kg
        moi = (principal(e) - principal(t)) / principal(t)
        c = np.array([e.com_m.x - t.com_m.x, e.com_m.y - t.com_m.y, e.com_m.z - t.com_m.z])
        com = c / max(1e-9, abs(t.com_m.z))
        return mass, moi, c, com

    def table3(self, end):
        out = {}
        if self.first_grasped is None:
            return out
        m, j, c, cr = self.errors(self.first_grasped)
        out["presensing"] = {"mass": m, "inertia": j.tolist(), "com": cr.tolist(), "com_error_m": float(np.linalg.norm(c))}
        stamps = sorted(s for s in self.est if self.first_grasped <= s <= end)
        m, j, c, cr = self.errors(stamps[-1])
        out["final"] = {"mass": m, "inertia": j.tolist(), "com": cr.tolist(), "com_error_m": float(np.linalg.norm(c))}
        since = None
        for s in stamps:
            m, j, c, _ = self.errors(s)
            ok = abs(m) < 0.04 and np.all(np.abs(j) < 0.20) and np.linalg.norm(c) < 0.002
            since = (since if since is not None else s) if ok else None
        t0 = self.contact if self.contact is not None else self.first_grasped
        out["convergence_s"] = since - t0 if since is not None else float("nan")
        out["grasp_confirmed_s"] = self.first_grasped - t0
        if self.liftoff is not None and since is not None:
            out["liftoff_after_contact_s"] = self.liftoff - t0
            out["convergence_after_liftoff_s"] = since - self.liftoff
        return out

    def finish(self):
        # A snapshot: the callbacks go on while this runs.
        self.est, self.truth = dict(self.est), dict(self.truth)
        st = self.status
        end = self.now
        result = {"phase": st.phase if st else "none", "failed": bool(st.failed) if st else True,
                  "reason": st.reason if st else "no mission status",
                  "estimate_ready_s": self.estimate_ready if self.estimate_ready is not None else float("nan"),
                  "contact_s": self.contact if self.contact is not None else float("nan"),
                  "pos_rmse_m": math.sqrt(self.sq / self.n) if self.n else float("nan"),
                  "pos_max_m": self.pos_max,
                  "att_rmse_rad": math.sqrt(self.att_sq / self.att_n) if self.att_n else float("nan"),
                  "att_max_rad": self.att_max,
                  "duration_s": end}
        if self.estimate is not None:
            result["presensed"] = {"label": self.estimate.label, "mass_kg": self.estimate.mass_kg,
                                   "size_m": [self.estimate.size.x, self.estimate.size.y, self.estimate.size.z],
                                   "prior_source": self.estimate.prior_source}
        if self.c_T is not None:
            result["thrust_coefficient_error"] = self.c_T / self.true_c_T - 1.0
        result.update(self.table3(self.release_t - 0.05 if self.release_t is not None else end))
        if self.object_pose is not None:
            o = self.object_pose
            err = math.hypot(o.x - self.place[0], o.y - self.place[1])
            on_table = abs(o.z - (self.place[2] + 0.5 * self.object_h)) < 0.03
            result["place_error_m"] = err
            result["object_on_table"] = bool(on_table)
            result["success"] = bool(st is not None and st.phase == "done" and not st.failed and not self.attached
                                     and on_table and err < 0.05)
        return result

    def write_record(self, result):
        import json
        stamps = sorted(s for s in self.est if s in self.truth)[::5]
        series = {"t": stamps,
                  "mass_est": [self.est[s].mass_kg for s in stamps],
                  "mass_true": [self.truth[s].mass_kg for s in stamps],
                  "inertia_est": [principal(self.est[s]).tolist() for s in stamps],
                  "inertia_true": [principal(self.truth[s]).tolist() for s in stamps],
                  "stage": [int(self.est[s].stage) for s in stamps],
                  "com_error_m": [float(np.linalg.norm(self.errors(s)[2])) for s in stamps],
                  "track": self.track, "contact_s": result.get("contact_s"), "result": result}
        with open(self.record, "w") as f:
            json.dump(series, f)

    def run(self):
        import json
        import time
        while not rospy.is_shutdown():
            done = self.status is not None and self.status.phase in ("done", "abort")
            if done or self.now > self.timeout:
                time.sleep(0.2)  # the last samples in flight
                result = self.finish()
                if self.record:
                    self.write_record(result)
                with open(self.output, "w") as f:
                    json.dump(result, f)
                return
            time.sleep(0.01)  # polling the callbacks' state


if __name__ == "__main__":
    rospy.init_node("mission_probe")
    Probe().run()
