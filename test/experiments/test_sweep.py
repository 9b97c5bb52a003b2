"""INTERFACES.md: an experiment's trials through GNU parallel (--jobs) or a Slurm job array
(--slurm) give the same JSON as one after another, to the last bit. Two Task 1 trials (the
coffee can placed at random per seed) run sequentially, with --jobs 2, and as the job directory
--slurm writes: its array tasks run as Slurm runs them (SLURM_ARRAY_TASK_ID set, two at a time)
and its merge step after; and, where a Slurm controller is reachable, submitted to it. Needs the
build the test runs in (FLYAWARE_BUILD_DIR is passed on) and GNU parallel (make setup)."""
import json
import os
import subprocess
import tempfile
import time
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXPERIMENT = os.path.join(ROOT, "scripts", "experiment")
TRIALS = ["pick-place", "--object", "coffee_can", "--trials", "2", "--seed", "11",
          "--object-spread", "0.1"]


def experiment(*args):
    p = subprocess.run([EXPERIMENT] + list(args), capture_output=True, text=True, timeout=1800)
    if p.returncode != 0:
        raise AssertionError("experiment %s failed (%d): %s" % (" ".join(args), p.returncode, p.stderr[-3000:]))
    return p.stdout


def run_tasks(directory, runs, at_once=2):
    """The array's tasks as Slurm runs them: bash array.sbatch with SLURM_ARRAY_TASK_ID set."""
    script = os.path.join(directory, "array.sbatch")
    for first in range(0, runs, at_once):
        procs = [subprocess.Popen(["bash", script], env=dict(os.environ, SLURM_ARRAY_TASK_ID=str(k)),
                                  stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
                 for k in range(first, min(first + at_once, runs))]
        for p in procs:
            _, err = p.communicate(timeout=900)
            if p.returncode != 0:
                raise AssertionError("array task failed (%d): %s" % (p.returncode, err[-3000:]))


class SweepTest(unittest.TestCase):
    maxDiff = None

    @classmethod
    def setUpClass(cls):
        cls.sequential = experiment(*TRIALS)

    def assertSameJson(self, out):
        # A lockstep wait that gave up or a sample a probe missed makes a run not the run of its
        # seed: named first, per trial, before the whole JSON is compared.
        for r in (json.loads(out), json.loads(self.sequential)):
            for t in r["per_object"]["coffee_can"]["trials"]:
                self.assertEqual(t["lockstep_stalls"], [], "seed %d" % t["seed"])
        self.assertEqual(out, self.sequential)

    def test_sequential_run_is_real(self):
        r = json.loads(self.sequential)
        self.assertEqual(r["trials_total"], 2)
        trials = r["per_object"]["coffee_can"]["trials"]
        self.assertEqual([t["seed"] for t in trials], [11, 12])
        self.assertEqual(r["success_rate"], 1.0)
        # Placed at random per seed: two different flights, not one repeated.
        self.assertEqual(len({t["pos_rmse_m"] for t in trials}), 2)

    def test_parallel_jobs_give_the_sequential_json(self):
        self.assertSameJson(experiment(*(TRIALS + ["--jobs", "2"])))

    def test_slurm_array_and_merge_give_the_sequential_json(self):
        with tempfile.TemporaryDirectory(prefix="flyaware_slurm_") as d:
            written = json.loads(experiment(*(TRIALS + ["--slurm", d])))
            self.assertEqual(written["runs"], 2)
            for name in ("array.sbatch", "merge.sbatch", "submit.sh"):
                self.assertTrue(os.access(os.path.join(d, name), os.X_OK), name)
            with open(os.path.join(d, "array.sbatch")) as f:
                self.assertIn("#SBATCH --array=0-1", f.read())
            # The merge refuses to summarise before every task has a result.
            p = subprocess.run(["bash", os.path.join(d, "merge.sbatch")], capture_output=True, text=True)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("no result of run(s) 0, 1", p.stderr)
            run_tasks(d, 2)
            subprocess.run(["bash", os.path.join(d, "merge.sbatch")], check=True, timeout=300)
            with open(os.path.join(d, "result.json")) as f:
                self.assertSameJson(f.read())

    def test_on_a_reachable_slurm_cluster(self):
        # Runs only where sinfo reaches a Slurm controller with an idle node (not on CI's machine,
        # where no slurmctld runs): the sweep submitted with submit.sh, waited for until its
        # merge step has written result.json.
        try:
            info = subprocess.run(["sinfo", "-h", "-t", "idle", "-o", "%n"], capture_output=True, text=True, timeout=20)
        except (OSError, subprocess.TimeoutExpired):
            self.skipTest("no Slurm client (sinfo)")
        if info.returncode != 0 or not info.stdout.strip():
            self.skipTest("no Slurm controller with an idle node reachable")
        with tempfile.TemporaryDirectory(prefix="flyaware_slurm_") as d:
            experiment(*(TRIALS + ["--slurm", d]))
            subprocess.run(["bash", os.path.join(d, "submit.sh")], check=True, timeout=60)
            result = os.path.join(d, "result.json")
            deadline = time.monotonic() + 1800
            while not os.path.exists(result) and time.monotonic() < deadline:
                time.sleep(2)  # polling interval of the wait for the merge job
            self.assertTrue(os.path.exists(result), "the Slurm sweep wrote no result: %s" % os.listdir(os.path.join(d, "logs")))
            with open(result) as f:
                self.assertSameJson(f.read())


if __name__ == "__main__":
    unittest.main()
