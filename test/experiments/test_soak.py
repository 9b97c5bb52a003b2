"""INTERFACES.md: scripts/experiment soak --missions N prints missions, failed, stalls and per node
rss_start_kb and rss_end_kb. Two missions (objects, placements and wind drawn from the seed): both
must be placed with no lockstep stall; every node of the graph must report its resident memory,
file descriptors and threads from /proc; pre-sensing and the prior service must be one process
serving both missions, the simulator and the onboard nodes one process per mission. Needs the
build the test runs in (FLYAWARE_BUILD_DIR is passed on)."""
import json
import os
import subprocess
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXPERIMENT = os.path.join(ROOT, "scripts", "experiment")


class SoakTest(unittest.TestCase):
    def test_two_missions_report_every_nodes_resources(self):
        p = subprocess.run([EXPERIMENT, "soak", "--missions", "2", "--seed", "5"], capture_output=True,
                           text=True, timeout=1200)
        self.assertEqual(p.returncode, 0, p.stderr[-3000:])
        r = json.loads(p.stdout)
        self.assertEqual((r["missions"], r["failed"], r["stalls"]), (2, 0, 0), r["per_mission"])
        self.assertTrue(all(abs(m["wind_m_s"]) <= r["wind_max_m_s"] for m in r["per_mission"]), r["per_mission"])
        for node in ("/mujoco_sim", "/mission", "/inertia_aggregator", "/rate_controller", "/presensing",
                     "/flight_controller", "/delta_arm", "/physical_prior_server"):
            self.assertIn(node, r["nodes"])
            n = r["nodes"][node]
            self.assertEqual(n["missions"], 2, node)
            self.assertGreater(n["rss_start_kb"], 1000, node)
            self.assertGreater(n["rss_end_kb"], 1000, node)
            self.assertGreater(n["fds_start"], 2, node)
            self.assertGreaterEqual(n["threads_start"], 1, node)
        for node in ("/presensing", "/physical_prior_server"):
            n = r["nodes"][node]
            self.assertEqual((n["kept_up"], n["processes"]), (True, 1), node)
            self.assertEqual(len(n["rss_end_series_kb"]), 2, node)
            self.assertEqual(n["rss_after_first_kb"], n["rss_end_series_kb"][0], node)
        for node in ("/mujoco_sim", "/mission", "/rate_controller"):
            self.assertEqual((r["nodes"][node]["kept_up"], r["nodes"][node]["processes"]), (False, 2), node)
        self.assertEqual(p.stderr.count("soak mission 1/2"), 1)
        self.assertEqual(p.stderr.count("soak mission 2/2"), 1)

    def test_zero_missions_is_refused(self):
        p = subprocess.run([EXPERIMENT, "soak", "--missions", "0"], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 2)
        self.assertIn("--missions must be >= 1", p.stderr)


if __name__ == "__main__":
    unittest.main()
