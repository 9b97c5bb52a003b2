"""Letting go of a light object (~unload_at_let_go of the inertia aggregator). The detector needs
the load gone for 0.5 s before it calls the object released; until then the system kept the
payload, so the position loop carried the weight of a box already on the drop table. For the
120 g tissue box that lifted the vehicle by 10 cm after the release in 11 of Task 1's 20 trials
(seed 4 here: pos max 0.104 m without the option, the same for PX4 and IAGS). With the option the
payload leaves the system as soon as the load is below the release threshold after the mission
let go, and the flight's worst error is that of the transport (0.025 m). The option is on by
default (session 14); the second test turns it off and checks that this trial still shows the
excursion, so the first one keeps testing what it names. Runs `scripts/experiment pick-place`
(the grasp mission, Task 1's protocol); needs the build the test runs in (FLYAWARE_BUILD_DIR is
passed on)."""
import json
import os
import subprocess
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXPERIMENT = os.path.join(ROOT, "scripts", "experiment")


def fly_tissue_box_seed_4(*launch_args):
    args = [EXPERIMENT, "pick-place", "--controller", "iags", "--object", "tissue_box", "--seed", "4",
            "--trials", "1", "--object-spread", "0.1"]
    for a in launch_args:
        args += ["--launch-arg", a]
    p = subprocess.run(args, capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        raise AssertionError("scripts/experiment exited %d: %s" % (p.returncode, p.stderr[-2000:]))
    return json.loads(p.stdout)["per_object"]["tissue_box"]["trials"][0]


class ReleaseTest(unittest.TestCase):

    def test_letting_go_of_the_tissue_box_does_not_lift_the_vehicle(self):
        t = fly_tissue_box_seed_4()  # the defaults: unload_at_let_go on
        self.assertTrue(t["success"], t.get("reason"))
        self.assertEqual(t["lockstep_stalls"], [])
        self.assertLess(t["pos_max_m"], 0.05)

    def test_without_the_unload_the_same_trial_rises(self):
        t = fly_tissue_box_seed_4("unload_at_let_go:=false")
        self.assertTrue(t["success"], t.get("reason"))
        self.assertEqual(t["lockstep_stalls"], [])
        self.assertGreater(t["pos_max_m"], 0.07)


if __name__ == "__main__":
    unittest.main()
