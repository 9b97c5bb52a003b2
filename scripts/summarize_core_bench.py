#!/usr/bin/env python3
"""Prints the medians of a Google Benchmark JSON report as a Markdown table, with each
benchmark's ratio to the baseline measured in the same run (BM_Baseline*)."""
import json
import subprocess
import sys


def main(path):
    report = json.load(open(path))
    medians = {}
    for b in report["benchmarks"]:
        if b.get("aggregate_name") == "median":
            scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[b["time_unit"]]
            medians[b["run_name"]] = b["real_time"] * scale
    baseline = next((v for k, v in medians.items() if k.startswith("BM_Baseline")), None)
    try:
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                                text=True).stdout.strip()
    except OSError:
        commit = "unknown"
    ctx = report.get("context", {})
    print("commit %s, %s CPUs at %s MHz (Google Benchmark library build: %s)" % (commit, ctx.get("num_cpus"), ctx.get("mhz_per_cpu"),
                                                  ctx.get("library_build_type", "")))
    print()
    print("| benchmark | median [ns] | vs baseline |")
    print("|---|---:|---:|")
    for name, ns in medians.items():
        ratio = "%.2f" % (ns / baseline) if baseline else "-"
        print("| %s | %.1f | %s |" % (name, ns, ratio))


if __name__ == "__main__":
    main(sys.argv[1])
