#!/usr/bin/env bash
# `make bench`: benchmarks and experiments. Writes results/ (generated, not committed).
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FLYAWARE_BUILD_DIR:-$here/build}"
results="$here/results"
mkdir -p "$results"

echo "== core micro-benchmarks (Google Benchmark, medians of 15 repetitions) =="
"$build/devel/lib/flyaware/flyaware_core_bench" \
  --benchmark_repetitions=15 --benchmark_report_aggregates_only=true \
  --benchmark_out="$results/core_bench.json" --benchmark_out_format=json > /dev/null
/usr/bin/python3 "$here/scripts/summarize_core_bench.py" "$results/core_bench.json" \
  | tee "$results/core_bench.md"

echo
echo "== simulator: real-time factor, render and physics cost (medians of 5 runs of 5 s) =="
"$build/devel/lib/flyaware/flyaware_sim_bench" 5 5 | tee "$results/sim_bench.json"

echo
echo "== experiment sim-check (10 s hover through ROS, lockstep) =="
"$here/scripts/experiment" sim-check --seed 1 | tee "$results/sim_check.json"
