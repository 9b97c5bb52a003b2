#!/usr/bin/env python3
"""Grasp-mission metrics against the simulator's ground truth (scripts/experiment inertia and
pick-place). It waits for the mission to end (done or abort), then writes:
- Table III: `presensing` and `final` relative errors of the system's m_t, c_t, J_t principal
  moments (presensing: the first SystemInertia after the grasp is confirmed, built on the
  pre-sensed prior; final: the last), `estimate_ready_s` (when the mission had the estimate and
  set off for the object),
  `convergence_s` after contact (the paper's criteria: mass 4 %, MoI 20 %, CoM 2 mm, entered and
  kept), contact being the moment the suction cup takes hold (simulator truth), and the same
  after lift-off (the object leaves the table);
- Task 1: `success` (mission done, the object released within 5 cm of the place target on the
  drop table), `pos_rmse_m` (vehicle against the reference, take-off to end), the place error;
- with ~resources (the soak): every node's resident memory, file descriptors and threads when
  the mission starts and when it ends;
- with ~fault_start_s (scripts/experiment faults): from the fault on, the largest position
  excursion from the reference, the vehicle's speed at each contact with the environment (the
  scenario object excepted) and its largest tilt, whether the object was lost before the release,
  and the first report of the fault (the rate controller's failsafe, the aggregator's held
  estimate, an unload, a mission abort): `detect_s` after the fault and its `reason`.
- `phase_times`: when the mission entered each phase (the first time).
Every sample is paired with the others by its stamp (the setpoint, attitude target and mission
phase in force at it), never by arrival, so the same seed gives the same numbers."""
import bisect
import math
import os
import threading

import numpy as np
import rospy
from flyaware.msg import AttitudeTarget, MassEstimate, MissionStatus, ObjectEstimate, RateControllerStatus, SimStatus, SystemInertia, TrajectorySetpoint
from geometry_msgs.msg import PoseStamped, Vector3Stamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Bool
from probe_util import StallWatch, write_json


MOVING_TAIL_S = 1.0  # the settling after a reference segment that the "moving" errors include


def node_resources():
    """Every node of the graph on this machine (the probe excepted): its pid (getPid), resident
    memory [kB], open file descriptors and threads, from /proc of that pid."""
    import rosgraph
    import rosnode
    import xmlrpc.client
    out = {}
    me = rospy.get_name()
    master = rosgraph.Master(me)
    for name in rosnode.get_node_names():
        if name == me:
            continue
        try:
            _, _, pid = xmlrpc.client.ServerProxy(master.lookupNode(name)).getPid(me)
            with open("/proc/%d/status" % pid) as f:
                status = dict(line.split(":", 1) for line in f if ":" in line)
            out[name] = {"pid": pid, "rss_kb": int(status["VmRSS"].split()[0]), "threads": int(status["Threads"]),
                         "fds": len(os.listdir("/proc/%d/fd" % pid))}
        except (OSError, KeyError, ValueError, TypeError, xmlrpc.client.Error, rosgraph.MasterError) as e:
            rospy.logwarn("mission_probe: no resources of %s: %s", name, e)
    return out


def principal(msg):
    return np.linalg.eigvalsh(np.array(msg.inertia_kg_m2).reshape(3, 3))


def simulated_thrust_coefficient():
    """The simulated rotors' c_T (config/sim.yaml's motor.thrust_coefficient)."""
    import yaml
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config", "sim.yaml")
    with open(path) as f:
        return float(yaml.safe_load(f)["motor"]["thrust_coefficient"])


class Probe:
    def __init__(self):
        self.output = rospy.get_param("~output")
        self.timeout = rospy.get_param("~timeout_s", 120.0)
        self.stalls = StallWatch()
        self.place = np.array(rospy.get_param("~place_position", [8.0, 0.0, 0.75]))
        self.object_h = rospy.get_param("~object_height_m", 0.1)
        self.record = rospy.get_param("~record", "")  # a JSON path for the time series (plots)
        self.resources = rospy.get_param("~resources", False)  # every node's RSS, fds, threads
        self.resources_start = {}
        self.fault_start = rospy.get_param("~fault_start_s", -1.0)
        # The fault's effects are watched until this sim time even when the mission ended first.
        self.observe_until = rospy.get_param("~observe_until_s", -1.0)
        self.kill_node = rospy.get_param("~kill_node", "")  # killed (SIGKILL) at ~kill_at_s of sim time
        self.kill_at = rospy.get_param("~kill_at_s", -1.0)
        self.killed = None
        self.back = None  # (sim, wall) time the killed node was answering again
        self.object_name = rospy.get_param("~object", "")
        self.reports = []  # (stamp, what reported the fault) from fault_start on
        self.contacts = []  # (stamp, environment geoms the vehicle touched)
        self.velocity = {}  # stamp -> ground-truth speed [m/s]
        self.track = []  # (t, position, reference, phase, attitude error)
        self.phase_errors = {}  # phase -> [samples, sum pos^2, sum att^2, att samples]
        self.odom = []  # (stamp, position, orientation) of the ground truth
        self.setpoints, self.att_targets, self.phases = {}, {}, []  # by stamp
        self.now = 0.0
        self.est, self.truth = {}, {}
        self.newest_est = None  # the newest SystemInertia's stamp
        self.status = None
        self.estimate = None
        self.contact = None
        self.first_grasped = None
        self.object_poses = []  # (stamp, position)
        self.attached = ""
        self.attached_at = []  # (stamp, attached object)
        self.rest_z = None
        self.release_t = None  # Table III ends where transport or the release begins
        self.liftoff = None
        self.subscribers = []
        self.lock, self.frozen = threading.Lock(), False
        self.start_pub = rospy.Publisher("mission/start", Bool, queue_size=1, latch=True)
        self.sub("/clock", Clock, self.on_clock, queue_size=100)
        self.sub("system_inertia", SystemInertia, self.on_est, queue_size=1000)
        self.sub("ground_truth/system_inertia", SystemInertia,
                         lambda m: self.truth.__setitem__(m.header.stamp.to_sec(), m), queue_size=1000)
        self.sub("mission/status", MissionStatus, self.on_status, queue_size=1000)
        self.sub("object_estimate", ObjectEstimate, self.on_object, queue_size=10)
        self.c_T = None
        self.true_c_T = rospy.get_param("~true_thrust_coefficient", simulated_thrust_coefficient())
        self.sub("mass_estimate", MassEstimate, self.on_mass, queue_size=1000)
        self.sub("rate_controller/status", RateControllerStatus, self.on_rate_status, queue_size=1000)
        self.sub("sim/status", SimStatus, self.on_sim, queue_size=1000)
        self.sub("flight/setpoint", TrajectorySetpoint,
                         lambda m: self.setpoints.__setitem__(m.header.stamp.to_sec(), m), queue_size=1000)
        self.sub("ground_truth/odom", Odometry, self.on_odom, queue_size=1000)
        self.sub("flight/attitude_target", AttitudeTarget,
                         lambda m: self.att_targets.__setitem__(m.header.stamp.to_sec(), m), queue_size=1000)
        self.sub("ground_truth/object_pose", PoseStamped, self.on_object_pose, queue_size=1000)
        # Through the MAVLink path (px4:=true): MC_*RATE_K as px4_sitl flies them, from the tick
        # each change is first used (latched; no publisher on the direct path).
        self.px4_gains = []  # (stamp, (K_roll, K_pitch, K_yaw))
        self.px4_sub = rospy.Subscriber("px4_sitl/gains", Vector3Stamped, self.on_px4_gains, queue_size=100)

    def sub(self, topic, msg_type, callback, **kwargs):
        """A subscription whose callback stops once the results are being computed."""
        def guarded(m):
            with self.lock:
                if not self.frozen:
                    callback(m)
        self.subscribers.append(rospy.Subscriber(topic, msg_type, guarded, **kwargs))

    def back_after(self, stamp):
        """The killed node answers again (a message stamped after the kill from its respawn)."""
        import time
        if stamp > self.killed + 1e-9:
            self.back = (stamp, time.monotonic() - self.killed_wall)
            self.report(stamp, "%s respawned: answering again %.1f s (wall) after the kill" % (
                self.kill_node, self.back[1]))

    def kill(self):
        """SIGKILL to ~kill_node (its pid from getPid), as a crash would end it."""
        import rosgraph
        import signal
        import xmlrpc.client
        import time
        self.killed, self.killed_wall = self.now, time.monotonic()
        try:
            uri = rosgraph.Master(rospy.get_name()).lookupNode(self.kill_node)
            _, _, pid = xmlrpc.client.ServerProxy(uri).getPid(rospy.get_name())
            os.kill(pid, signal.SIGKILL)
            rospy.logwarn("mission_probe: killed %s (pid %d) at t = %.3f s", self.kill_node, pid, self.now)
        except (OSError, xmlrpc.client.Error, rosgraph.MasterError) as e:
            rospy.logerr("mission_probe: could not kill %s: %s", self.kill_node, e)

    def start_mission(self):
        """Lets the mission start (~wait_for_start) once every subscription is connected, so that
        the probe sees every run from its first sample (the simulator holds its first tick)."""
        import time
        deadline = time.monotonic() + 60.0
        while any(s.get_num_connections() == 0 for s in self.subscribers) and time.monotonic() < deadline \
                and not rospy.is_shutdown():
            time.sleep(0.05)
        missing = [s.name for s in self.subscribers if s.get_num_connections() == 0]
        if missing:
            rospy.logwarn("mission_probe: no publisher on %s; starting anyway", ", ".join(missing))
        if self.resources:
            self.resources_start = node_resources()
        self.start_pub.publish(Bool(data=True))

    def report(self, stamp, what):
        if self.fault_start >= 0.0 and stamp >= self.fault_start - 1e-9:
            self.reports.append((stamp, what))

    def on_mass(self, m):
        self.c_T = m.thrust_coefficient
        if not m.inputs_valid:
            self.report(m.header.stamp.to_sec(), "inertia_aggregator: missing or invalid input, estimate held")
        if m.actuator_fault:
            self.report(m.header.stamp.to_sec(), "inertia_aggregator: " + m.actuator_fault)
        if m.inputs_valid and m.rotor_speeds_modelled:
            self.report(m.header.stamp.to_sec(), "inertia_aggregator: ESC telemetry lost, rotor speeds from the commands")

    def on_rate_status(self, m):
        if m.failsafe:
            self.report(m.header.stamp.to_sec(), "rate_controller: " + m.failsafe)

    def on_status(self, m):
        self.status = m
        if m.failed:
            self.report(m.header.stamp.to_sec(), "mission: " + m.reason)
        self.phases.append((m.header.stamp.to_sec(), m.phase))
        # Table III's window (grasp, lift, hover) ends where transport (or the release) begins:
        # a 4 m/s transport swings the held object on its compliant cup, which no rigid model sees.
        if m.phase in ("transport", "release") and self.release_t is None:
            self.release_t = m.header.stamp.to_sec()

    def on_clock(self, m):
        self.now = m.clock.to_sec()

    def on_est(self, m):
        s = m.header.stamp.to_sec()
        held = (SystemInertia.GRASPED, SystemInertia.ADAPTED)
        letting_go = self.status is not None and self.status.phase in ("release", "retreat", "land", "done")
        newest = self.newest_est
        if newest is not None and newest < s and self.est[newest].stage in held and m.stage not in held \
                and not letting_go:
            self.report(s, "inertia_aggregator: the load left the system estimate (stage %d)" % m.stage)
        if self.killed is not None and self.back is None and self.kill_node == "/inertia_aggregator":
            self.back_after(s)
        self.est[s] = m
        if newest is None or s > newest:
            self.newest_est = s
        if self.first_grasped is None and m.stage in (SystemInertia.GRASPED, SystemInertia.ADAPTED):
            self.first_grasped = s

    def on_object(self, m):
        if m.found and self.estimate is None:
            self.estimate = m
        for w in m.warnings:  # (when it came: a stale frame's answer carries the frame's stamp)
            self.report(max(self.now, m.header.stamp.to_sec()), "presensing: " + w)
        if self.killed is not None and self.back is None and self.kill_node == "/presensing":
            self.back_after(m.header.stamp.to_sec())

    @staticmethod
    def append_once(samples, stamp, *values):
        """One sample per stamp: the simulator sends its first tick again until every node has
        answered it, so a probe that connected late still gets it, and one in time gets it twice."""
        if not samples or samples[-1][0] != stamp:
            samples.append((stamp,) + values)

    def on_sim(self, m):
        touched = [g for g in m.vehicle_contacts if not (self.object_name and self.object_name in g)]
        if touched and self.fault_start >= 0.0:
            self.contacts.append((m.header.stamp.to_sec(), touched))
        if m.attached_object and self.contact is None:
            self.contact = m.header.stamp.to_sec()
        self.attached = m.attached_object
        self.append_once(self.attached_at, m.header.stamp.to_sec(), m.attached_object)

    def on_object_pose(self, m):
        if self.rest_z is None:
            self.rest_z = m.pose.position.z
        self.append_once(self.object_poses, m.header.stamp.to_sec(), m.pose.position)

    def lift_off(self):
        """When the held object left the table (the whole load on the vehicle): the first pose
        above its rest while attached, both by stamp (sim/status and the object pose come on
        two connections, so their order of arrival is no input)."""
        att_t = [x[0] for x in self.attached_at]
        att_v = [x[1] for x in self.attached_at]
        for t, p in self.object_poses:
            if p.z > self.rest_z + 0.002 and self.at(att_t, att_v, t):
                return t
        return None

    def on_px4_gains(self, m):
        with self.lock:
            if not self.frozen:
                self.px4_gains.append((m.header.stamp.to_sec(), (m.vector.x, m.vector.y, m.vector.z)))

    def gain_delay(self):
        """The delay from a K_k change to PX4 flying it, per axis: from the first SystemInertia
        whose diag(K_k) left its first value by more than px4_bridge's 2 % threshold to the first
        tick px4_sitl flies an MC_*RATE_K that did the same; and how many gain changes it flew."""
        if not self.px4_gains or not self.est:
            return None
        stamps = sorted(self.est)
        kk = [(s, (self.est[s].K_k_diag.x, self.est[s].K_k_diag.y, self.est[s].K_k_diag.z)) for s in stamps]
        out = {"changes_flown": len(self.px4_gains) - 1, "delay_s": []}
        for axis in range(3):
            k0, g0 = kk[0][1][axis], self.px4_gains[0][1][axis]
            moved = lambda v, ref: abs(v - ref) > 0.02 * abs(ref)
            t_k = next((s for s, v in kk if moved(v[axis], k0)), None)
            t_g = next((s for s, v in self.px4_gains if moved(v[axis], g0)), None)
            out["delay_s"].append(t_g - t_k if t_k is not None and t_g is not None else float("nan"))
        return out

    def on_odom(self, m):
        self.append_once(self.odom, m.header.stamp.to_sec(), m.pose.pose.position, m.pose.pose.orientation)
        if self.fault_start >= 0.0:
            v = m.twist.twist.linear  # base_link axes: its norm is the speed
            self.velocity[m.header.stamp.to_sec()] = math.sqrt(v.x * v.x + v.y * v.y + v.z * v.z)

    def fault_effects(self, end):
        """What the fault did, from fault_start to the end of the mission."""
        t0 = self.fault_start
        sp_t = sorted(self.setpoints)
        sp_v = [self.setpoints[s] for s in sp_t]
        excursion, tilt = 0.0, 0.0
        for t, p, q in self.odom:
            if t < t0 or t > end:
                continue
            ref = self.at(sp_t, sp_v, t)
            if ref is not None:
                r = ref.position_m
                excursion = max(excursion, math.sqrt((p.x - r.x) ** 2 + (p.y - r.y) ** 2 + (p.z - r.z) ** 2))
            # The tilt: the angle of the body z axis from the vertical.
            tilt = max(tilt, math.acos(max(-1.0, min(1.0, 1.0 - 2.0 * (q.x * q.x + q.y * q.y)))))
        impacts = []
        for t, geoms in self.contacts:
            if t >= t0:
                speed = self.velocity.get(t)
                if speed is None and self.velocity:
                    speed = self.velocity[min(self.velocity, key=lambda s: abs(s - t))]
                impacts.append({"t_s": t, "geoms": geoms, "speed_m_s": speed or 0.0})
        released = [t for t, ph in self.phases if ph == "release"]
        release_t = min(released) if released else float("inf")
        # Held just before the fault (the status at its tick already shows the fault's effect).
        held_at_fault = self.at([x[0] for x in self.attached_at], [x[1] for x in self.attached_at], t0 - 0.005)
        lost_t = next((t for t, a in self.attached_at if t >= t0 and held_at_fault and not a), None)
        reports = sorted(self.reports)
        first = reports[0] if reports else None
        return {"fault_start_s": t0, "max_excursion_m": excursion, "max_tilt_rad": tilt,
                "impact_speed_m_s": max((i["speed_m_s"] for i in impacts), default=0.0),
                "table_impact_speed_m_s": max((i["speed_m_s"] for i in impacts
                                               if any("table" in g for g in i["geoms"])), default=0.0),
                "contacts": sorted({g for i in impacts for g in i["geoms"]}),
                "impacts": impacts[:10],
                "object_lost": bool(lost_t is not None and lost_t < release_t),
                "detect_s": first[0] - t0 if first else float("nan"),
                "reason": first[1] if first else "",
                "reasons": sorted(set(r for _, r in reports))[:8]}

    @staticmethod
    def at(stamps, values, t):
        """The value in force at t: the latest stamped at or before it."""
        i = bisect.bisect_right(stamps, t + 1e-9) - 1
        return values[i] if i >= 0 else None

    def tracking(self, end):
        """Position and attitude errors against the setpoint and attitude target in force, from
        take-off to the end of the mission."""
        sp_t = sorted(self.setpoints)
        sp_v = [self.setpoints[s] for s in sp_t]
        at_t = sorted(self.att_targets)
        at_v = [self.att_targets[s] for s in at_t]
        ph = sorted(self.phases, key=lambda x: x[0])
        ph_t, ph_v = [x[0] for x in ph], [x[1] for x in ph]
        e_pos, e_att = [], []
        # The same errors while the reference moves and for MOVING_TAIL_S after each segment:
        # windows as long for every controller (the segments are the same), where the whole
        # flight also counts the hover a controller spends waiting to arrive within tolerance.
        m_pos, m_att = [], []
        moved_t = -1e9
        for t, p, q in sorted(self.odom, key=lambda x: x[0]):
            phase, ref = self.at(ph_t, ph_v, t), self.at(sp_t, sp_v, t)
            if t > end or ref is None or phase in (None, "idle", "done", "abort"):
                continue
            r = ref.position_m
            e_pos.append(math.sqrt((p.x - r.x) ** 2 + (p.y - r.y) ** 2 + (p.z - r.z) ** 2))
            v = ref.velocity_m_s
            if abs(v.x) + abs(v.y) + abs(v.z) > 1e-9:
                moved_t = t
            moving = t - moved_t <= MOVING_TAIL_S
            if moving:
                m_pos.append(e_pos[-1])
            tgt = self.at(at_t, at_v, t)
            a = None
            if tgt is not None:
                o = tgt.orientation
                dot = abs(q.w * o.w + q.x * o.x + q.y * o.y + q.z * o.z)
                a = 2.0 * math.acos(min(1.0, dot))
                e_att.append(a)
                if moving:
                    m_att.append(a)
            if self.record:
                # Squared errors per phase (where a variant wins or loses), and a 20 Hz series on
                # the same stamps in every run.
                acc = self.phase_errors.setdefault(phase, [0, 0.0, 0.0, 0])
                acc[0] += 1
                acc[1] += e_pos[-1] ** 2
                if a is not None:
                    acc[2] += a * a
                    acc[3] += 1
                if round(t * 100) % 5 == 0:
                    self.track.append((t, [p.x, p.y, p.z], [r.x, r.y, r.z], phase, a))
        rms = lambda e: math.sqrt(sum(x * x for x in e) / len(e)) if e else float("nan")
        return {"pos_rmse_m": rms(e_pos), "pos_max_m": max(e_pos, default=float("nan")),
                "att_rmse_rad": rms(e_att), "att_max_rad": max(e_att, default=float("nan")),
                "moving": {"pos_rmse_m": rms(m_pos), "att_rmse_rad": rms(m_att), "samples": len(m_pos),
                           "tail_s": MOVING_TAIL_S}}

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

    def status_gaps(self, end):
        """The mission publishes its status on every phase change and every 10th sample: a
        longer gap means status messages were lost (the phases, hence the windows of the metrics,
        would not be those of the run), reported like a stall."""
        t = sorted(s for s, _ in self.phases if s <= end)
        return ["mission_probe: no mission/status between t = %.2f and %.2f s" % (a, b)
                for a, b in zip(t, t[1:]) if b - a > 0.105][:5]

    def odom_gaps(self, end):
        """The ground truth (100 Hz) from the mission's first status to its end, every sample: a
        missing one (the first included, sent before the probe's connection was up) would change
        the tracking errors of one run only, reported like a stall."""
        if not self.phases:
            return []
        t = [s for s, _, _ in self.odom if s <= end]
        first = min(s for s, _ in self.phases)
        if not t or t[0] > first + 1e-6:
            return ["mission_probe: no ground-truth odometry at the mission's first sample (t = %.2f s)" % first]
        return ["mission_probe: no ground-truth odometry between t = %.2f and %.2f s" % (a, b)
                for a, b in zip(t, t[1:]) if b - a > 0.0105][:5]

    def finish(self):
        with self.lock:
            self.frozen = True  # the data stay as they are from here
        st = self.status
        self.liftoff = self.lift_off() if self.object_poses else None
        # The end: the mission's own stamp of done/abort (the probe's clock on a timeout).
        ended = [t for t, ph in self.phases if ph in ("done", "abort")]
        end = min(ended) if ended else self.now
        ready = [t for t, ph in self.phases if ph == "approach"]
        result = {"phase": st.phase if st else "none", "failed": bool(st.failed) if st else True,
                  "reason": st.reason if st else "no mission status",
                  "estimate_ready_s": min(ready) if ready else float("nan"),
                  "contact_s": self.contact if self.contact is not None else float("nan"),
                  "duration_s": end, "lockstep_stalls": self.stalls.result() + self.status_gaps(end) + self.odom_gaps(end)}
        result.update(self.tracking(end))
        if self.estimate is not None:
            result["presensed"] = {"label": self.estimate.label, "mass_kg": self.estimate.mass_kg,
                                   "size_m": [self.estimate.size.x, self.estimate.size.y, self.estimate.size.z],
                                   "prior_source": self.estimate.prior_source,
                                   "warnings": list(self.estimate.warnings)}
        if self.c_T is not None:
            result["thrust_coefficient_error"] = self.c_T / self.true_c_T - 1.0
        result["phase_times"] = {}
        for t, ph in sorted(self.phases):
            result["phase_times"].setdefault(ph, t)
        if self.fault_start >= 0.0:
            result["fault"] = self.fault_effects(max(end, min(self.now, self.observe_until)))
        delay = self.gain_delay()
        if delay is not None:
            result["px4_gain_delay"] = delay
        result.update(self.table3(self.release_t - 0.05 if self.release_t is not None else end))
        if self.resources:
            end_r = node_resources()
            result["resources"] = {n: {"pid": r["pid"], "rss_start_kb": r["rss_kb"], "rss_end_kb": end_r[n]["rss_kb"],
                                       "fds_start": r["fds"], "fds_end": end_r[n]["fds"],
                                       "threads_start": r["threads"], "threads_end": end_r[n]["threads"]}
                                   for n, r in self.resources_start.items() if n in end_r}
        o = self.at([x[0] for x in self.object_poses], [x[1] for x in self.object_poses], end)
        attached = self.at([x[0] for x in self.attached_at], [x[1] for x in self.attached_at], end) or ""
        if o is not None:
            err = math.hypot(o.x - self.place[0], o.y - self.place[1])
            on_table = abs(o.z - (self.place[2] + 0.5 * self.object_h)) < 0.03
            result["place_error_m"] = err
            result["object_on_table"] = bool(on_table)
            result["success"] = bool(st is not None and st.phase == "done" and not st.failed and not attached
                                     and on_table and err < 0.05)
        return result

    def write_record(self, result):
        stamps = sorted(s for s in self.est if s in self.truth and round(s * 100) % 5 == 0)
        series = {"t": stamps,
                  "mass_est": [self.est[s].mass_kg for s in stamps],
                  "mass_true": [self.truth[s].mass_kg for s in stamps],
                  "inertia_est": [principal(self.est[s]).tolist() for s in stamps],
                  "inertia_true": [principal(self.truth[s]).tolist() for s in stamps],
                  "stage": [int(self.est[s].stage) for s in stamps],
                  "com_error_m": [float(np.linalg.norm(self.errors(s)[2])) for s in stamps],
                  "track": self.track, "contact_s": result.get("contact_s"), "result": result,
                  "phase_errors": {ph: {"samples": n, "pos_sq_sum": sp, "att_sq_sum": sa, "att_samples": na}
                                   for ph, (n, sp, sa, na) in self.phase_errors.items()}}
        write_json(self.record, series)

    def passed(self, t):
        """Every stream the metrics read has delivered a sample stamped at or after t."""
        with self.lock:
            upto = lambda d: not d or max(d) >= t  # (a stream that never came is not waited for)
            return (bool(self.odom) and self.odom[-1][0] >= t and upto(self.setpoints)
                    and upto(self.att_targets) and upto(self.est)
                    and (not self.attached_at or self.attached_at[-1][0] >= t)
                    and (not self.object_poses or self.object_poses[-1][0] >= t))

    def run(self):
        import time
        self.start_mission()
        while not rospy.is_shutdown():
            done = self.status is not None and self.status.phase in ("done", "abort") \
                and self.now >= self.observe_until
            if done or self.now > self.timeout:
                # The samples up to the end still in flight: wait until every stream the metrics
                # read has passed it (they come on connections of their own).
                end = self.status.header.stamp.to_sec() if done else self.now
                deadline = time.monotonic() + 5.0
                while not self.passed(end + 0.05) and time.monotonic() < deadline \
                        and not rospy.is_shutdown():
                    time.sleep(0.01)
                result = self.finish()
                if self.record:
                    self.write_record(result)
                write_json(self.output, result)
                return
            if self.kill_node and self.killed is None and self.now >= self.kill_at:
                self.kill()
            time.sleep(0.01)  # polling the callbacks' state


if __name__ == "__main__":
    rospy.init_node("mission_probe")
    Probe().run()
