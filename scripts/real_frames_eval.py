#!/usr/bin/python3
"""real_frames_eval.py [SHARED_DATA_DIR] [--config FILE]: pre-sensing on the real RealSense frames of
SHARED_DATA_DIR/real_rgbd (default ../shared/data) through `scripts/flyaware presense`, one JSON
object on stdout: per prompt whether the estimated box's centre projects into the annotated pixel
box, its size, shape, mass and latency; `grounded` of `cases`, the share of grounded boxes with an
everyday object's size (1.5-45 cm in every dimension) and the median latency. --config: a
presensing.yaml other than config/presensing.yaml."""
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def main():
    args = sys.argv[1:]
    config = []
    if "--config" in args:
        k = args.index("--config")
        config = ["--config", args[k + 1]]
        del args[k:k + 2]
    data = args[0] if args else os.path.join(ROOT, "..", "shared", "data")
    d = os.path.join(data, "real_rgbd")
    spec = json.load(open(os.path.join(d, "prompts.json")))
    k = spec["intrinsics"]
    intr = "%s,%s,%s,%s" % (k["fx"], k["fy"], k["cx"], k["cy"])
    cases = []
    for c in spec["cases"]:
        f = os.path.join(d, c["frame"])
        p = subprocess.run([os.path.join(HERE, "flyaware"), "presense", "--color", f + "-color.png",
                            "--depth", f + "-depth.png", "--intrinsics", intr,
                            "--depth-scale", str(spec["depth_unit_m"]), "--prompt", c["prompt"]] + config,
                           capture_output=True, text=True, timeout=120)
        rec = {"frame": c["frame"], "prompt": c["prompt"], "found": False, "grounded": False}
        try:
            out = json.loads(p.stdout)
        except ValueError:
            rec["error"] = p.stderr.strip()[:200]
            cases.append(rec)
            continue
        rec["latency_ms"] = out.get("latency_ms")
        rec["answered_by"] = out.get("answered_by")
        if out.get("found"):
            x, y, z = out["box"]["center"]
            u, v = k["fx"] * x / z + k["cx"], k["fy"] * y / z + k["cy"]
            x0, y0, x1, y1 = c["box"]
            size = out["box"]["size"]
            rec.update(found=True, grounded=x0 <= u <= x1 and y0 <= v <= y1, pixel=[u, v],
                       label=out["label"], shape=out["shape"], size=size, mass_kg=out["mass"],
                       plausible_size=0.015 <= min(size) and max(size) <= 0.45)
        else:
            rec["reason"] = out.get("reason", "")
        cases.append(rec)
    grounded = [c for c in cases if c["grounded"]]
    lat = [c["latency_ms"] for c in cases if c.get("latency_ms") is not None]
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    print(json.dumps({"commit": commit, "cases": len(cases), "grounded": len(grounded),
                      "grounding_accuracy": len(grounded) / max(1, len(cases)),
                      "plausible_size_share": sum(c["plausible_size"] for c in grounded) / max(1, len(grounded)),
                      "latency_ms_median": statistics.median(lat) if lat else None,
                      "detail": cases}, indent=1))


if __name__ == "__main__":
    main()
