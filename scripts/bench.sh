#!/usr/bin/env bash
# `make bench`: benchmarks and experiments. Writes results/ (generated, not committed).
# The experiments of several runs run FLYAWARE_JOBS at a time through GNU parallel (default: the
# number of cores; the same JSON as one at a time). The issue's sizes (20 trials per object in
# Task 1, 16 per Table IV row) take hours on two cores:
#   FLYAWARE_TRIALS=20 FLYAWARE_ABLATION_TRIALS=8 make bench
# or on a cluster: scripts/experiment ... --slurm DIR (README, "Sweeps").
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="${FLYAWARE_JOBS:-$(nproc)}"
build="${FLYAWARE_BUILD_DIR:-$here/build}"
results="$here/results"
mkdir -p "$results"

# A Google Benchmark binary's aggregates: google_bench NAME REPETITIONS writes results/NAME.json
# and its summary results/NAME.md.
google_bench() {
  "$build/devel/lib/flyaware/flyaware_$1" \
    --benchmark_repetitions="$2" --benchmark_report_aggregates_only=true \
    --benchmark_out="$results/$1.json" --benchmark_out_format=json > /dev/null
  /usr/bin/python3 "$here/scripts/summarize_core_bench.py" "$results/$1.json" | tee "$results/$1.md"
}

# An experiment with the simulator's fidelity effects on (config/sim.yaml) into results/NAME.json,
# then the same in the ideal simulator into results/NAME_ideal.json: fidelity_pair NAME ARGS...
fidelity_pair() {
  local name="$1"; shift
  "$here/scripts/experiment" "$@" > "$results/$name.json"
  "$here/scripts/experiment" "$@" --launch-arg fidelity:=false > "$results/${name}_ideal.json"
}

echo "== core micro-benchmarks (Google Benchmark, medians of 15 repetitions) =="
google_bench core_bench 15

echo
echo "== simulator: real-time factor, render and physics cost (medians of 5 runs of 5 s) =="
"$build/devel/lib/flyaware/flyaware_sim_bench" 5 5 | tee "$results/sim_bench.json"

echo
echo "== inner-loop latency, IMU sample to MotorCommand at 1 kHz: separate processes, one nodelet manager =="
for mode in processes nodelets; do
  (source "$build/devel/setup.bash" && PATH=/usr/sbin:/usr/bin:/sbin:/bin \
    ROS_MASTER_URI="http://127.0.0.1:$((11400 + RANDOM % 500))" \
    roslaunch -p "$((11400 + RANDOM % 500))" flyaware loop_latency.launch \
      nodelets:=$([[ $mode == nodelets ]] && echo true || echo false) \
      output:="$results/loop_latency_$mode.json" > "$results/loop_latency_$mode.log" 2>&1) || true
  if [[ -f "$results/loop_latency_$mode.json" ]]; then
    /usr/bin/python3 -c "import json, sys; p = sys.argv[1]; d = json.load(open(p)); d['commit'] = sys.argv[2]; json.dump(d, open(p, 'w'))" \
      "$results/loop_latency_$mode.json" "$(git -C "$here" rev-parse --short HEAD)"
    cat "$results/loop_latency_$mode.json"; echo
  else
    echo "(loop_latency $mode: no result, see results/loop_latency_$mode.log)"
  fi
done

echo
echo "== experiment sim-check (10 s hover through ROS, lockstep) =="
"$here/scripts/experiment" sim-check --seed 1 | tee "$results/sim_check.json"

echo
echo "== rate-loop robustness (paper's bounds) and Bode plot =="
"$here/scripts/flyaware" margins --bode true > "$results/margins.json"
/usr/bin/python3 -c "import json; d=json.load(open('$results/margins.json')); d.pop('axes'); print(json.dumps(d))"
/usr/bin/python3 "$here/scripts/plot_bode.py" "$results/margins.json" "$results/bode.png"

echo
echo "== system identification of G_m (Eq. 12) =="
"$here/scripts/experiment" sysid | tee "$results/sysid.json" | /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin); print('K_m %.3f tau_m %.4f s' % (d['K_m'], d['tau_m_s']))"

echo
echo "== Table II hover benchmark (9 objects per controller; fidelity effects on, then ideal) =="
for c in px4 l1 dob iags iags_dob; do
  fidelity_pair "hover_$c" hover --controller "$c" --jobs "$jobs"
  /usr/bin/python3 -c "import json; d=json.load(open('$results/hover_$c.json')); i=json.load(open('$results/hover_${c}_ideal.json')); print('%-8s pos RMSE %.4f max %.4f m, roll RMSE %.4f max %.4f rad (ideal: %.4f m, %.4f rad)' % ('$c', d['pos_rmse_m'], d['pos_max_m'], d['roll_rmse_rad'], d['roll_max_rad'], i['pos_rmse_m'], i['roll_rmse_rad']))"
done

echo
echo "== post-grasp adaptation (the eight objects, prior 10 % light) =="
"$here/scripts/experiment" adaptation --jobs "$jobs" > "$results/adaptation.json"
/usr/bin/python3 -c "import json; d=json.load(open('$results/adaptation.json')); print('final |m_t| error mean %.3f %%, |J_t| error max %.2f %%, convergence max %.2f s' % (100*d['final_mass_abs_mean'], 100*d['final_inertia_abs_max'], d['convergence_s_max']))"

echo
echo "== pre-sensing latency per 640x480 frame, renders and real frames (Google Benchmark, medians of 10) =="
google_bench perception_bench 10

echo
echo "== pre-sensing on cluttered tabletop renders (300 views, 4-10 objects, D435i artefacts) =="
"$build/devel/lib/flyaware/flyaware_presense_eval" --scenes clutter --views 300 --seed 1 > "$results/presense_clutter.json"
/usr/bin/python3 -c "import json; d=json.load(open('$results/presense_clutter.json')); print('grounding %.1f %%, size %.1f %%, shape %.1f %% over %d targets, latency median %.0f ms' % (100*d['grounding_accuracy'], 100*d['size_accuracy'], 100*d['shape_accuracy'], d['targets'], d['latency_ms_median']))"

echo
echo "== pre-sensing on the real RealSense frames of ../shared/data/real_rgbd =="
/usr/bin/python3 "$here/scripts/real_frames_eval.py" > "$results/real_frames.json"
/usr/bin/python3 -c "import json; d=json.load(open('$results/real_frames.json')); print('%d of %d prompts grounded, latency median %.0f ms' % (d['grounded'], d['cases'], d['latency_ms_median']))"

echo
echo "== the same with supervoxels + LCCP instead of Euclidean clusters (segmentation.lccp) =="
sed 's/^  lccp: false/  lccp: true /' "$here/config/presensing.yaml" > "$results/presensing_lccp.yaml"
"$build/devel/lib/flyaware/flyaware_presense_eval" --scenes clutter --views 300 --seed 1 \
  --config "$results/presensing_lccp.yaml" > "$results/presense_clutter_lccp.json"
/usr/bin/python3 "$here/scripts/real_frames_eval.py" --config "$results/presensing_lccp.yaml" > "$results/real_frames_lccp.json"
/usr/bin/python3 -c "import json; c=json.load(open('$results/presense_clutter_lccp.json')); r=json.load(open('$results/real_frames_lccp.json')); print('renders: grounding %.1f %%, size %.1f %%; real: %d of %d grounded' % (100*c['grounding_accuracy'], 100*c['size_accuracy'], r['grounded'], r['cases']))"

echo
echo "== pre-sensing accuracy on simulator renders (8 objects x 0.5-3 m x 3 yaws, noise on) =="
"$build/devel/lib/flyaware/flyaware_presense_eval" --seed 1 > "$results/presense_eval.json"
/usr/bin/python3 -c "import json; d=json.load(open('$results/presense_eval.json')); print('size accuracy %.1f %% (paper 90.6 %%), shape %.1f %%, found %.1f %%, mass |error| median %.1f %%, latency median %.0f ms' % (100*d['size_accuracy'], 100*d['shape_accuracy'], 100*d['found_rate'], 100*d['mass_error_median'], d['latency_ms_median']))"

echo
echo "== the knowledge-base prior on real products (test/data/product_masses.csv) and the paper's objects =="
/usr/bin/python3 "$here/scripts/prior_products_eval.py" > "$results/prior_products.json"
/usr/bin/python3 -c "import json; d=json.load(open('$results/prior_products.json')); print('%d products: |mass error| median %.1f %%, p90 %.1f %%, within 2 sigma %.1f %%; paper objects max %.1f %%' % (d['products'], 100*d['mass_error_median'], 100*d['mass_error_p90'], 100*d['within_2_sigma'], 100*d['paper_objects_error_max']))"

echo
echo "== Table III: inertia estimation through the grasp mission (the eight objects) =="
fidelity_pair inertia inertia --jobs "$jobs"
fidelity_pair inertia_offcentre inertia --object coffee_can --grasp-offset 0.02,0
for e in rotor_drag body_drag ground_effect rotor_spread battery_sag imu_vibration mocap_latency servo_play; do
  "$here/scripts/experiment" inertia --object coffee_can --launch-arg "fidelity:=only:$e" > "$results/inertia_only_$e.json"
done
/usr/bin/python3 -c "import json; d=json.load(open('$results/inertia.json')); print('final |m_t| error max %.3f %%, |J_t| max %.3f %%, CoM max %.2f mm, convergence max %.2f s after contact' % (100*d['final_mass_abs_max'], 100*d['final_inertia_abs_max'], 1000*d['final_com_error_m_max'], d['convergence_s_max']))"

echo
echo "== where the final J_t error comes from: the coffee can and the cardboard box, effects on and ideal =="
bags="$(mktemp -d)"
for run in coffee_can: cardboard_box: coffee_can:_ideal cardboard_box:_ideal; do
  obj="${run%%:*}"; suffix="${run#*:}"
  flag=""; [[ $suffix == _ideal ]] && flag="--launch-arg fidelity:=false"
  "$here/scripts/experiment" inertia --object "$obj" $flag --bag "$bags/$obj.bag" > "$bags/$obj.json"
  # At the probe's last sample (the end of the hover), the flight's Table III row.
  at="$(/usr/bin/python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['duration_s'])" "$bags/$obj.json")"
  (source "$build/devel/setup.bash" && /usr/bin/python3 "$here/scripts/inertia_error_split.py" "$bags/$obj.bag" \
    --object "$obj" --at "$at") > "$results/inertia_split_$obj$suffix.json"
  rm -f "$bags/$obj.bag"
  /usr/bin/python3 -c "import json, sys; d=json.load(open(sys.argv[1])); print(sys.argv[2], 'J_t roll/pitch/yaw', ' '.join('%+.3f' % v for v in d['J_t_error_pct']), '%:', ', '.join('%s %s' % (k, ' '.join('%+.3f' % v for v in p)) for k, p in d['parts_pct'].items()))" \
    "$results/inertia_split_$obj$suffix.json" "$obj$suffix"
done
rm -rf "$bags"

echo
echo "== Task 1: pick and place (the eight objects, ${FLYAWARE_TRIALS:-1} trial(s) each, placed within +-${FLYAWARE_OBJECT_SPREAD:-0.1} m, PX4, IAGS and IAGS + DOB; fidelity effects on, then ideal) =="
for c in px4 iags iags_dob; do
  fidelity_pair "pick_place_$c" pick-place --controller "$c" --trials "${FLYAWARE_TRIALS:-1}" --jobs "$jobs" \
    --object-spread "${FLYAWARE_OBJECT_SPREAD:-0.1}"
  /usr/bin/python3 -c "import json; d=json.load(open('$results/pick_place_$c.json')); print('%-5s success %.1f %% of %d, pos RMSE %.4f +- %.4f m' % ('$c', 100*d['success_rate'], d['trials_total'], d['pos_rmse_m_mean'], d['pos_rmse_m_std']))"
done
echo "tracking error per controller (the coffee can, seed 1): $results/tracking_controllers.png"
for c in px4 iags; do
  "$here/scripts/experiment" pick-place --controller "$c" --object coffee_can \
    --record "$results/track_$c.json" > /dev/null
done
/usr/bin/python3 "$here/scripts/plot_tracking.py" "$results/tracking_controllers.png" \
  "PX4=$results/track_px4.json" "IAGS=$results/track_iags.json"

echo
echo "== IAGS forms: Eq. (11) against PX4's MC_*RATE_K (Table II, Task 2, Task 1 on the coffee can) =="
for form in paper px4_param; do
  "$here/scripts/experiment" hover --controller iags --jobs "$jobs" --launch-arg iags_form:=$form > "$results/iags_form_hover_$form.json"
  "$here/scripts/experiment" gate-wind --controller iags --launch-arg iags_form:=$form > "$results/iags_form_gate_wind_$form.json"
  "$here/scripts/experiment" pick-place --controller iags --object coffee_can --trials 2 --jobs "$jobs" \
    --launch-arg iags_form:=$form > "$results/iags_form_pick_place_$form.json"
  /usr/bin/python3 -c "import json; h=json.load(open('$results/iags_form_hover_$form.json')); g=json.load(open('$results/iags_form_gate_wind_$form.json')); p=json.load(open('$results/iags_form_pick_place_$form.json')); print('%-9s hover pos %.4f m, gate pos %.4f m, pick-place pos %.4f m' % ('$form', h['pos_rmse_m'], g['pos_rmse_m'], p['pos_rmse_m_mean']))"
done

echo
echo "== the MAVLink path: Table II and a Task 1 trial through px4_bridge and px4_sitl beside the direct path =="
for c in px4 iags; do
  for path in direct px4; do
    flag=""; [[ $path == px4 ]] && flag="--px4"
    "$here/scripts/experiment" hover --controller "$c" --jobs "$jobs" $flag > "$results/mavlink_path_hover_${path}_$c.json"
    "$here/scripts/experiment" pick-place --controller "$c" --object coffee_can --trials 1 --seed 1 $flag \
      > "$results/mavlink_path_pick_place_${path}_$c.json"
  done
  /usr/bin/python3 -c "import json; r=lambda n: json.load(open('$results/mavlink_path_%s_$c.json' % n)); print('%-4s hover pos direct %.4f m, MAVLink %.4f m; pick-place pos direct %.4f m, MAVLink %.4f m' % ('$c', r('hover_direct')['pos_rmse_m'], r('hover_px4')['pos_rmse_m'], r('pick_place_direct')['pos_rmse_m_mean'], r('pick_place_px4')['pos_rmse_m_mean']))"
done

echo
echo "== soak: ${FLYAWARE_SOAK_MISSIONS:-100} consecutive Task 1 missions (random objects, placements, seeds, wind) =="
# One chain: the kept-up pre-sensing and prior service serve every mission (--jobs N would split
# the missions into N chains of their own).
"$here/scripts/experiment" soak --missions "${FLYAWARE_SOAK_MISSIONS:-100}" --seed 1 > "$results/soak.json"
/usr/bin/python3 -c "import json; d=json.load(open('$results/soak.json')); print('%d missions, %d failed, %d stalls' % (d['missions'], d['failed'], d['stalls']))"

echo
echo "== faults injected in flight: Task 1, each fault at each phase =="
"$here/scripts/experiment" faults --seed 1 --jobs "$jobs" > "$results/faults.json"
/usr/bin/python3 -c "import json; d=json.load(open('$results/faults.json')); print('%d of %d fault cases survived' % (d['survived'], d['injected']))"

echo
echo "== experiment sweeps: Task 1 trials per hour, one at a time and through GNU parallel =="
/usr/bin/python3 "$here/scripts/sweep_throughput.py" --jobs-list "1,$jobs" > "$results/sweep_throughput.json"
/usr/bin/python3 -c "import json; d=json.load(open('$results/sweep_throughput.json')); print(', '.join('%d job(s): %.0f trials/h' % (r['jobs'], r['trials_per_hour']) for r in d['runs']) + ('; the same JSON' if d['same_json'] else '; DIFFERENT JSON'))"

echo
echo "== results/RESULTS.md =="
/usr/bin/python3 "$here/scripts/make_results.py" "$results"
echo "written"

echo
echo "== Task 2: gate with lateral wind (coffee can held, arm folded), PX4, IAGS and IAGS + DOB; effects on, then ideal =="
for c in px4 iags iags_dob; do
  fidelity_pair "gate_wind_$c" gate-wind --controller "$c" --jobs "$jobs"
  /usr/bin/python3 -c "import json; d=json.load(open('$results/gate_wind_$c.json')); print('%-5s pos %.4f m, vel %.4f m/s, att %.4f rad, rate %.4f rad/s, rate loop %.4f rad/s, passed %s (clearance %.1f cm, contacts %s)' % ('$c', d['pos_rmse_m'], d['vel_rmse_m_s'], d['att_rmse_rad'], d['rate_rmse_rad_s'], d['rate_loop_rmse_rad_s'], d['passed_gate'], 100*d['gate_clearance_m'], d['gate_contacts'] or 'none'))"
done
/usr/bin/python3 "$here/scripts/make_results.py" "$results"

echo
echo "== Table IV: ablation (coffee can and coke can, ${FLYAWARE_ABLATION_TRIALS:-2} randomly placed trials each) =="
for b in px4 dob; do
  for v in pre+dobm pre dobm baseline; do
    fidelity_pair "ablation_${b}_${v}" ablation --variant "$v" --base "$b" --trials "${FLYAWARE_ABLATION_TRIALS:-2}" --jobs "$jobs"
    /usr/bin/python3 -c "import json; d=json.load(open('$results/ablation_${b}_${v}.json')); print('%-4s %-9s pos %.4f max %.4f m, att %.4f max %.4f rad' % ('$b', '$v', d['pos_rmse_m'], d['pos_max_m'], d['att_rmse_rad'], d['att_max_rad']))"
  done
done
/usr/bin/python3 "$here/scripts/make_results.py" "$results"
