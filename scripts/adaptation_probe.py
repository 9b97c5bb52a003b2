#!/usr/bin/env python3
"""Post-grasp adaptation metrics against the simulator's ground truth, the paper's convergence
criteria (Wuest et al. 2019): the estimate enters and stays within mass 4 %, MoI 20 % (every
principal moment) and CoM 2 mm. Contact is at t = 0 (the object is held from the start)."""

import numpy as np
import rospy
from probe_util import finish_after
from flyaware.msg import SystemInertia
from rosgraph_msgs.msg import Clock


FIRST_SAMPLE_S = 0.015  # the first tick's stamp (0.01 s at 100 Hz) and a margin


def principal(msg):
    return np.linalg.eigvalsh(np.array(msg.inertia_kg_m2).reshape(3, 3))


class Probe:
    def __init__(self):
        self.output = rospy.get_param("~output")
        self.duration = rospy.get_param("~duration_s", 5.0)
        self.est, self.truth = {}, {}
        self.now = 0.0
        rospy.Subscriber("/clock", Clock, lambda m: setattr(self, "now", m.clock.to_sec()), queue_size=100)
        rospy.Subscriber("system_inertia", SystemInertia, lambda m: self.est.__setitem__(m.header.stamp.to_sec(), m), queue_size=1000)
        rospy.Subscriber("ground_truth/system_inertia", SystemInertia,
                         lambda m: self.truth.__setitem__(m.header.stamp.to_sec(), m), queue_size=1000)

    def errors(self, e, t):
        mass = (e.mass_kg - t.mass_kg) / t.mass_kg
        moi = (principal(e) - principal(t)) / principal(t)
        com = np.array([e.com_m.x - t.com_m.x, e.com_m.y - t.com_m.y, e.com_m.z - t.com_m.z])
        return mass, moi, com

    def finish(self):
        stamps = sorted(s for s in self.est if s in self.truth and s <= self.duration)
        converged_since = None
        for s in stamps:
            m, j, c = self.errors(self.est[s], self.truth[s])
            ok = abs(m) < 0.04 and np.all(np.abs(j) < 0.20) and np.linalg.norm(c) < 0.002
            if ok and converged_since is None:
                converged_since = s
            if not ok:
                converged_since = None
        last = stamps[-1]
        m, j, c = self.errors(self.est[last], self.truth[last])
        result = {"final": {"mass": m, "inertia": j.tolist(), "com": (c / max(1e-9, abs(self.truth[last].com_m.z))).tolist(),
                            "com_error_m": float(np.linalg.norm(c))},
                  "convergence_s": converged_since if converged_since is not None else float("nan"),
                  "stage": int(self.est[last].stage), "samples": len(stamps)}
        # The simulator does not wait for this probe: on a loaded machine it may connect after the
        # first samples, and the window would start late (the flight itself is the same).
        first = min(min(self.truth, default=float("inf")), min(self.est, default=float("inf")))
        if first > FIRST_SAMPLE_S:
            result["probe_late_s"] = first
        return result

    def run(self):
        finish_after(lambda: self.now, self.duration, self.finish, self.output)


if __name__ == "__main__":
    rospy.init_node("adaptation_probe")
    Probe().run()
