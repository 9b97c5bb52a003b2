#!/usr/bin/env bash
# `make fuzz`: libFuzzer with ASan + UBSan on every parser of outside input (fuzz/), built with
# Debian's clang into build-fuzz/. Each target starts from its committed seeds (fuzz/corpus/T)
# and a working corpus in build-fuzz/corpus/T, and runs for --runs N executions (default 10^6)
# or --seconds S. Prints per target the executions, the coverage (edges, features) and the
# findings; writes build-fuzz/fuzz_results.json; exits 1 on any crash, leak, timeout or OOM
# (its input is kept in build-fuzz/artifacts/).
#   scripts/fuzz.sh [--runs N | --seconds S] [--jobs J] [TARGET ...]
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FLYAWARE_FUZZ_BUILD:-$here/build-fuzz}"
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
runs=1000000 seconds="" jobs=2 targets=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) targets+=("$1"); shift ;;
  esac
done
all=(platform_yaml control_yaml sim_yaml presensing_yaml knowledge_base description prompt
  vlm_reply mask_reply pcd png cli_args mavlink faults)
[[ ${#targets[@]} -gt 0 ]] || targets=("${all[@]}")

mkdir -p "$build"
CXX=clang++-14 cmake -S "$here/fuzz" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$build/cmake.log" 2>&1 \
  || { cat "$build/cmake.log"; exit 1; }
make -C "$build" -j"$jobs" --no-print-directory $(printf 'fuzz_%s ' "${targets[@]}") > "$build/make.log" 2>&1 \
  || { tail -40 "$build/make.log"; exit 1; }

export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
budget=(-runs="$runs")
[[ -n "$seconds" ]] && budget=(-max_total_time="$seconds")
mkdir -p "$build/artifacts" "$build/logs"
run_one() {
  local t="$1"
  mkdir -p "$build/corpus/$t"
  rm -f "$build/artifacts/$t-"*
  local max_len=8192  # a config file or a reply; a description, prompt or command line is short
  case "$t" in description|prompt|cli_args|faults) max_len=1024 ;; esac
  "$build/fuzz_$t" "${budget[@]}" -rss_limit_mb=2048 -timeout=25 -max_len="$max_len" -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$t-" "$build/corpus/$t" "$here/fuzz/corpus/$t" \
    > "$build/logs/$t.log" 2>&1
  echo $? > "$build/logs/$t.rc"
}
export -f run_one
export build here
export budget_str="${budget[*]}"
# GNU parallel is not required: xargs runs `jobs` targets at a time.
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'budget=($budget_str); run_one {}'

/usr/bin/python3 - "$build" "${targets[@]}" <<'PY'
import glob, json, os, re, sys
build, targets = sys.argv[1], sys.argv[2:]
rows, bad = [], 0
for t in targets:
    log = open(os.path.join(build, "logs", t + ".log"), errors="replace").read()
    rc = int(open(os.path.join(build, "logs", t + ".rc")).read())
    stat = lambda k: int(m.group(1)) if (m := re.search(r"stat::%s:\s+(\d+)" % k, log)) else None
    cov = re.findall(r"cov: (\d+) ft: (\d+)", log)
    found = sorted(os.path.basename(p) for p in glob.glob(os.path.join(build, "artifacts", t + "-*")))
    row = {"target": t, "executions": stat("number_of_executed_units"), "exec_per_s": stat("average_exec_per_sec"),
           "edges": int(cov[-1][0]) if cov else None, "features": int(cov[-1][1]) if cov else None,
           "corpus": len(os.listdir(os.path.join(build, "corpus", t))), "findings": found, "exit": rc}
    bad += 1 if (found or rc != 0) else 0
    rows.append(row)
    print("%-16s %10s execs %7s/s  cov %5s ft %6s  corpus %5d  %s" % (
        t, row["executions"], row["exec_per_s"], row["edges"], row["features"], row["corpus"],
        "findings: " + ", ".join(found) if found else ("exit %d (see %s)" % (rc, os.path.join(build, "logs", t + ".log")) if rc else "clean")))
json.dump({"targets": rows, "findings": bad}, open(os.path.join(build, "fuzz_results.json"), "w"), indent=1)
sys.exit(1 if bad else 0)
PY
