#!/usr/bin/env bash
# `make test-sanitize`: the project built with AddressSanitizer and UndefinedBehaviorSanitizer
# (-fsanitize=address,undefined -fno-sanitize-recover=all) into its own directory, then every
# gtest, the in-process closed-loop flights (test_closed_loop), the CLI contract tests and the
# flight rostest (simulator, flight and rate controllers, delta arm: all built that way) run
# under it. Any finding fails the run; test/sanitize/lsan.supp lists, each with its reason, the
# leak reports inside Debian's libraries that are suppressed, and `debian_cases` below the one test
# case that runs with an ASan check off for a finding inside Debian's PCL.
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FLYAWARE_SANITIZE_BUILD:-$here/build-sanitize}"
jobs="${JOBS:-$(nproc)}"
# Eigen assumes malloc's 16-byte alignment except under ASan (__SANITIZE_ADDRESS__), where it
# switches to its own offset allocator. Debian's PCL is built without ASan and frees such memory
# with plain free (a bad-free in pcl::SupervoxelClustering): the define keeps our Eigen's
# allocator the one Debian's libraries were built with (glibc and ASan both align to 16 bytes).
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
export PATH=/usr/sbin:/usr/bin:/sbin:/bin

started=$(date +%s)
mkdir -p "$build"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DCATKIN_ENABLE_TESTING=ON -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" > "$build/cmake.log" 2>&1 \
  || { cat "$build/cmake.log"; exit 1; }

# Every gtest CMakeLists.txt registers (catkin_add_gtest, directly or in a foreach over names).
mapfile -t gtests < <(/usr/bin/python3 - "$here/CMakeLists.txt" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
names = []
for listed, body in re.findall(r"foreach\(name ([^)]*)\)(.*?)endforeach\(\)", text, re.S):
    if "catkin_add_gtest(test_${name}" in body:
        names += ["test_" + n for n in listed.split()]
names += re.findall(r"catkin_add_gtest\((test_[a-z0-9_]+) ", text)
print("\n".join(dict.fromkeys(names)))
PY
)
((${#gtests[@]} >= 40)) || { echo "test-sanitize: found only ${#gtests[@]} gtests in CMakeLists.txt"; exit 1; }
nodes=(flyaware_cli flyaware_presense_eval mujoco_sim rate_controller flight_controller delta_arm
  inertia_aggregator sim_hover_harness test_flight)
# catkin's `tests` target depends on every test executable, so make builds them side by side; the
# top-level Makefile would build goals named one by one in turn, a single-file test on one core.
make -C "$build" -j"$jobs" --no-print-directory tests
make -C "$build" -j"$jobs" --no-print-directory "${gtests[@]}" "${nodes[@]}"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$here/test/sanitize/lsan.supp:print_suppressions=0"
# Mesa unloads its DRI driver at eglTerminate; the driver's globals then leave the address space,
# and what they pointed to (still reachable until then) reads as leaked, from "<unknown module>".
# Preloading the driver keeps it mapped, so LeakSanitizer scans it as it does every other library.
# (The sanitizer runtimes must come first in a preload list.)
dri=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so
preload="$(gcc -print-file-name=libasan.so) $(gcc -print-file-name=libubsan.so)"
[[ -f "$dri" ]] && preload="$preload $dri"
# The sanitized binaries the CLI tests run, wrapped so that the preload reaches them (not python).
wrap="$build/wrap/devel/lib/flyaware"
mkdir -p "$wrap"
for b in flyaware_cli flyaware_presense_eval; do
  printf '#!/usr/bin/env bash\nLD_PRELOAD="%s" exec "%s" "$@"\n' "$preload" "$build/devel/lib/flyaware/$b" > "$wrap/$b"
  chmod +x "$wrap/$b"
done
# Findings inside Debian's libraries, by test case, and the ASan option each case runs with:
# - SupervoxelsAndLccp*: pcl::SupervoxelClustering<PointXYZRGBA>::makeSupervoxels (precompiled in
#   libpcl_segmentation.so.1.13) allocates a supervoxel's voxel cloud with malloc (Eigen's aligned
#   operator new) and its shared_ptr in libpcl_common frees it with operator delete: an
#   alloc-dealloc-mismatch with both ends in PCL (glibc's free serves both outside ASan). The case
#   runs with that one check off; every other check stays on, and every other case runs with all.
declare -A debian_cases=([test_instance_segmentation]="*SupervoxelsAndLccp*")
declare -A debian_options=([test_instance_segmentation]="alloc_dealloc_mismatch=0")
failed=()
runGtest() {  # test, log, gtest filter, extra ASan options
  if ASAN_OPTIONS="$ASAN_OPTIONS${4:+:$4}" LD_PRELOAD="$preload" \
      "$build/devel/lib/flyaware/$1" --gtest_filter="$3" > "$2" 2>&1; then
    echo "ok      $1 ($3${4:+, $4})"
  else
    echo "FAILED  $1 ($3) (see $2)"; tail -30 "$2"; failed+=("$1")
  fi
}
for t in "${gtests[@]}"; do
  if [[ -n "${debian_cases[$t]:-}" ]]; then
    runGtest "$t" "$build/$t.log" "-${debian_cases[$t]}"
    runGtest "$t" "$build/$t.debian.log" "${debian_cases[$t]}" "${debian_options[$t]}"
  else
    runGtest "$t" "$build/$t.log" "*"
  fi
done
if FLYAWARE_BUILD_DIR="$build/wrap" /usr/bin/nosetests3 "$here/test/cli/test_cli.py" > "$build/test_cli.log" 2>&1; then
  echo "ok      test_cli.py (the CLI under the sanitizers)"
else
  echo "FAILED  test_cli.py"; tail -40 "$build/test_cli.log"; failed+=(test_cli.py)
fi
# The flight rostest with the sanitized nodes (the sanitize build's devel space first on the path):
# it must pass, and no node may have logged a sanitizer report.
export ROS_LOG_DIR="$build/ros_log"
rm -rf "$ROS_LOG_DIR"
if (source "$build/devel/setup.bash" && rostest --results-base-dir "$build/test_results" \
      flyaware flight.test > "$build/rostest_flight.log" 2>&1) \
    && ! grep -rlE "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:" "$ROS_LOG_DIR" "$build/rostest_flight.log"; then
  echo "ok      rostest flight.test (simulator, flight and rate controllers, delta arm, aggregator)"
else
  echo "FAILED  rostest flight.test"; tail -40 "$build/rostest_flight.log"; failed+=(flight.test)
fi
# The run's summary for RESULTS.md (scripts/bench.sh copies it into results/).
commit="$(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)"
/usr/bin/python3 - "$build/sanitize.json" "$commit" "${#gtests[@]}" "$(($(date +%s) - started))" "${failed[@]}" <<'PY'
import json, sys
path, commit, gtests, seconds, failed = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5:]
with open(path, "w") as f:
    json.dump({"commit": commit, "gtests": gtests, "cli_tests": True, "rostests": ["flight.test"],
               "failed": failed, "seconds": seconds}, f, indent=1)
PY
if ((${#failed[@]})); then
  echo "test-sanitize: ${#failed[@]} failed: ${failed[*]}"; exit 1
fi
echo "test-sanitize: clean (${#gtests[@]} gtests, the CLI tests, the flight rostest)"
