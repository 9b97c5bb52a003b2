#!/usr/bin/env bash
# `make demo`: the main job headless. The simulated grasp mission (launch/grasp_mission.launch:
# simulator, onboard stack, pre-sensing, mission) picks the coffee can named in plain words,
# carries it 5 m and places it; then a summary and plots in results/demo_*.png.
set -eo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FLYAWARE_BUILD_DIR:-$here/build}"
results="$here/results"
mkdir -p "$results"
object="${DEMO_OBJECT:-coffee_can}"
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
record="$results/demo_record.json"
echo "== FlyAware demo: pick and place '$object' from a prompt (headless, lockstep simulator) =="
"$here/scripts/experiment" pick-place --controller iags_dob --object "$object" --record "$record" > "$results/demo.json"
/usr/bin/python3 - "$results/demo.json" "$here/sim/models/objects/objects.yaml" "$object" <<'PY'
import json, sys, yaml
r = json.load(open(sys.argv[1]))["per_object"][sys.argv[3]]["trials"][0]
truth = yaml.safe_load(open(sys.argv[2]))["objects"][sys.argv[3]]
p = r.get("presensed", {})
print("prompt            : %s" % truth["description"])
print("mission           : %s%s" % (r["phase"], " (FAILED: %s)" % r["reason"] if r["failed"] else ""))
if p:
    print("pre-sensed        : %s, size %s m, mass %.3f kg (%s)  | truth %s m, %.3f kg" % (
        p["label"], ", ".join("%.3f" % v for v in p["size_m"]), p["mass_kg"], p["prior_source"],
        ", ".join("%.3f" % v for v in truth["size_m"]), truth["mass_kg"]))
    print("estimate ready    : %.2f s after start" % r["estimate_ready_s"])
for stage in ("presensing", "final"):
    if stage in r:
        s = r[stage]
        print("%-18s: system m_t error %+.3f %%, J_t errors %s %%, c_t error %.2f mm" % (
            "after pre-sensing" if stage == "presensing" else "adapted (final)", 100 * s["mass"],
            ", ".join("%+.2f" % (100 * v) for v in s["inertia"]), 1000 * s["com_error_m"]))
if "convergence_s" in r:
    print("converged         : %.2f s after contact (%.2f s after lift-off)" % (
        r["convergence_s"], r.get("convergence_after_liftoff_s", float("nan"))))
print("tracking RMSE     : %.3f m (vehicle vs reference, take-off to end)" % r["pos_rmse_m"])
if "place_error_m" in r:
    print("placed            : %s, %.3f m from the target" % ("yes" if r.get("success") else "no", r["place_error_m"]))
PY
/usr/bin/python3 "$here/scripts/plot_mission.py" "$record" "$results/demo"
echo "plots             : $results/demo_inertia.png, $results/demo_tracking.png"
