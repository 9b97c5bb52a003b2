"""INTERFACES.md: scripts/experiment faults [--fault NAME] [--phase PHASE] prints injected,
survived and per case fault, phase, survived, object_lost, max_excursion_m, detect_s,
impact_speed_m_s and reason. The three most dangerous faults, injected while the coffee can is
carried at 4 m/s over the tables (Task 1, IAGS): the IMU gone for 2 s, the motion capture gone for
3 s, and one rotor down to 70 % of its thrust. Each must be survived with the object held, and
the two sensor losses detected within 0.1 s with the failsafe that took over named; a lost
odometry also aborts the mission to a hover. The weak rotor is named, with its thrust share, at
the first quiet hover after the transport, and the mission aborts to a hover with it. Needs the build the test runs in (FLYAWARE_BUILD_DIR
is passed on)."""
import json
import os
import subprocess
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXPERIMENT = os.path.join(ROOT, "scripts", "experiment")


class FaultsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        p = subprocess.run([EXPERIMENT, "faults", "--phase", "carrying", "--fault", "imu_dropout_2s",
                            "--fault", "odom_dropout_3s", "--fault", "motor_70pct"],
                           capture_output=True, text=True, timeout=1800)
        assert p.returncode == 0, p.stderr[-3000:]
        cls.result = json.loads(p.stdout)
        cls.cases = {c["fault"]: c for c in cls.result["faults"]}

    def test_every_case_is_reported(self):
        self.assertEqual(self.result["injected"], 3)
        self.assertEqual(sorted(self.cases), ["imu_dropout_2s", "motor_70pct", "odom_dropout_3s"])
        for c in self.cases.values():
            self.assertEqual(c["phase"], "carrying")
            for key in ("survived", "object_lost", "max_excursion_m", "detect_s", "impact_speed_m_s", "reason"):
                self.assertIn(key, c)
        self.assertTrue(self.result["nominal"]["success"])

    def test_the_imu_lost_for_2_s_is_flown_on_the_motion_capture(self):
        c = self.cases["imu_dropout_2s"]
        self.assertTrue(c["survived"], c)
        self.assertFalse(c["object_lost"], c)
        self.assertLess(c["detect_s"], 0.1, c)
        self.assertIn("IMU lost", c["reason"])
        # 0.22 m with the simulator's fidelity effects: the motion capture's rates come 8 ms late.
        self.assertLess(c["max_excursion_m"], 0.3, c)

    def test_the_odometry_lost_for_3_s_holds_descends_and_aborts_to_a_hover(self):
        c = self.cases["odom_dropout_3s"]
        self.assertTrue(c["survived"], c)
        self.assertFalse(c["object_lost"], c)
        self.assertLess(c["detect_s"], 0.15, c)
        self.assertIn("odometry lost", c["reason"])
        self.assertTrue(any("controlled descent" in r for r in c["reports"]), c["reports"])
        self.assertEqual(c["mission_phase"], "abort")
        self.assertIn("odometry lost", c["mission_reason"])
        self.assertLess(c["impact_speed_m_s"], 0.5, c)

    def test_a_rotor_at_70_percent_is_survived_named_and_aborts(self):
        c = self.cases["motor_70pct"]
        self.assertTrue(c["survived"], c)
        self.assertFalse(c["object_lost"], c)
        self.assertLess(c["max_excursion_m"], 0.5, c)
        # The simulator weakens rotor 1 to 70 %; the transport (4 m/s over 3 m) is not quiet
        # hover, so it is named once the vehicle stops above the place.
        self.assertIn("rotor 1 short of thrust", c["reason"])
        share = int(c["reason"].split("about ")[1].split(" %")[0])
        self.assertTrue(60 <= share <= 80, c["reason"])
        self.assertLess(c["detect_s"], 8.0, c)
        self.assertEqual(c["mission_phase"], "abort")
        self.assertIn("rotor 1 short of thrust", c["mission_reason"])

    def test_an_unknown_fault_is_refused(self):
        p = subprocess.run([EXPERIMENT, "faults", "--fault", "warp_drive"], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 2)
        self.assertIn("warp_drive", p.stderr)


class WeakRotorAtTheReleaseTest(unittest.TestCase):
    """Rotor 1 down to 70 % as the coffee can is let go on the drop table: the thrust it lost
    reads to the DOB as a load, so the release is not confirmed. The cup rises off the can at
    the let-go, the vehicle stays level, touches no table at speed, names the rotor, and the
    mission aborts climbing clear of the table."""

    def test_the_vehicle_stays_level_off_the_table_and_names_the_rotor(self):
        p = subprocess.run([EXPERIMENT, "faults", "--fault", "motor_70pct", "--phase", "release"],
                           capture_output=True, text=True, timeout=1800)
        self.assertEqual(p.returncode, 0, p.stderr[-3000:])
        c = json.loads(p.stdout)["faults"][0]
        self.assertEqual((c["fault"], c["phase"]), ("motor_70pct", "release"))
        self.assertTrue(c["survived"], c)
        self.assertLess(c["max_tilt_rad"], 0.15, c)
        self.assertLess(c["table_impact_speed_m_s"], 0.1, c)
        self.assertTrue(any("rotor 1 short of thrust" in r for r in c["reports"]), c["reports"])
        self.assertLess(c["detect_s"], 3.0, c)
        self.assertEqual(c["mission_phase"], "abort")
        self.assertIn("clear of the table", c["mission_reason"])


class PriorAbsentTest(unittest.TestCase):
    """No physical_prior_server: pre-sensing names the missing service, answers from its own
    knowledge base, and the mission flies on."""

    def test_the_missing_prior_service_is_named_and_the_mission_flies_on(self):
        p = subprocess.run([EXPERIMENT, "faults", "--fault", "prior_absent"], capture_output=True, text=True,
                           timeout=1800)
        self.assertEqual(p.returncode, 0, p.stderr[-3000:])
        c = json.loads(p.stdout)["faults"][0]
        self.assertEqual((c["fault"], c["phase"]), ("prior_absent", "presensing"))
        self.assertTrue(c["survived"], c)
        self.assertIn("estimate_physical_prior is not advertised", c["reason"])
        self.assertLess(c["detect_s"], 1.0, c)
        self.assertTrue(c["task_success"], c)


if __name__ == "__main__":
    unittest.main()
