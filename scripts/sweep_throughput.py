#!/usr/bin/env python3
"""sweep_throughput.py [--trials N] [--jobs-list 1,2]: Task 1 trials per hour of wall time on this
machine, run one after another and through GNU parallel (scripts/experiment --jobs), the same
seeds each time; prints one JSON object with the wall time and trials per hour per job count, the
speed-up over one job (measured in the same run), and whether every run gave the same JSON."""
import argparse
import json
import os
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
EXPERIMENT = os.path.join(ROOT, "scripts", "experiment")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=4)
    parser.add_argument("--jobs-list", default="1,2")
    parser.add_argument("--seed", type=int, default=11)
    args = parser.parse_args()
    jobs_list = [int(j) for j in args.jobs_list.split(",")]
    command = ["pick-place", "--object", "coffee_can", "--trials", str(args.trials), "--seed", str(args.seed),
               "--object-spread", "0.1"]
    runs, outputs = [], []
    for jobs in jobs_list:
        start = time.monotonic()
        p = subprocess.run([EXPERIMENT] + command + ["--jobs", str(jobs)], capture_output=True, text=True)
        wall = time.monotonic() - start
        if p.returncode != 0:
            sys.exit("experiment --jobs %d failed: %s" % (jobs, p.stderr[-2000:]))
        outputs.append(p.stdout)
        runs.append({"jobs": jobs, "wall_s": wall, "trials_per_hour": 3600.0 * args.trials / wall})
    base = runs[0]["wall_s"]
    for r in runs:
        r["speedup"] = base / r["wall_s"]
    print(json.dumps({"experiment": "sweep_throughput", "command": "scripts/experiment " + " ".join(command),
                      "trials": args.trials, "cores": os.cpu_count(), "runs": runs,
                      "same_json": all(o == outputs[0] for o in outputs),
                      "commit": json.loads(outputs[0])["commit"]}))


if __name__ == "__main__":
    main()
