"""INTERFACES.md: scripts/experiment soak --missions N prints missions, failed, stalls and per node
rss_start_kb and rss_end_kb. One mission (an object and placement drawn from the seed): it must be
placed with no lockstep stall, and every node of the graph must report its resident memory, file
descriptors and threads from /proc at the mission's start and end. Needs the build the test runs in
(FLYAWARE_BUILD_DIR is passed on)."""
import json
import os
import subprocess
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXPERIMENT = os.path.join(ROOT, "scripts", "experiment")


class SoakTest(unittest.TestCase):
    def test_one_mission_reports_every_nodes_resources(self):
        p = subprocess.run([EXPERIMENT, "soak", "--missions", "1", "--seed", "5"], capture_output=True,
                           text=True, timeout=900)
        self.assertEqual(p.returncode, 0, p.stderr[-3000:])
        r = json.loads(p.stdout)
        self.assertEqual((r["missions"], r["failed"], r["stalls"]), (1, 0, 0), r["per_mission"])
        for node in ("/mujoco_sim", "/mission", "/inertia_aggregator", "/rate_controller", "/presensing",
                     "/flight_controller", "/delta_arm", "/physical_prior_server"):
            self.assertIn(node, r["nodes"])
            n = r["nodes"][node]
            self.assertGreater(n["rss_start_kb"], 1000, node)
            self.assertGreater(n["rss_end_kb"], 1000, node)
            self.assertGreater(n["fds_start"], 2, node)
            self.assertGreaterEqual(n["threads_start"], 1, node)
        self.assertEqual(p.stderr.count("soak mission 1/1"), 1)

    def test_zero_missions_is_refused(self):
        p = subprocess.run([EXPERIMENT, "soak", "--missions", "0"], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 2)
        self.assertIn("--missions must be >= 1", p.stderr)


if __name__ == "__main__":
    unittest.main()
