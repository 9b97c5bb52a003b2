#!/usr/bin/env python3
"""merge_trials.py OUT.json IN.json [IN.json ...]: one pick-place or ablation result from runs
of the same experiment over consecutive seed ranges (e.g. `--trials 10 --seed 1` and
`--trials 10 --seed 11` equal `--trials 20 --seed 1`, the same seed giving the same trial).
Refuses inputs of different experiments, controllers or variants, or with a seed twice."""
import json
import sys

from trial_stats import ablation_summary, pick_place_summary


def main(out_path, paths):
    runs = [json.load(open(p)) for p in paths]
    first = runs[0]
    same = ("experiment", "controller", "variant", "base")
    for r, p in zip(runs, paths):
        for k in same:
            if r.get(k) != first.get(k):
                sys.exit("error: %s has %s = %r, %s has %r" % (p, k, r.get(k), paths[0], first.get(k)))
    merged = {"experiment": first["experiment"], "commit": ",".join(sorted({r["commit"] for r in runs})),
              "seed": min(r["seed"] for r in runs), "controller": first["controller"],
              "object": first.get("object"), "merged_from": [r["seed"] for r in runs]}
    if first["experiment"] == "pick-place":
        per_object = {}
        for r in runs:
            for name, o in r["per_object"].items():
                per_object.setdefault(name, []).extend(o["trials"])
        for name, trials in per_object.items():
            seeds = [t["seed"] for t in trials]
            if len(set(seeds)) != len(seeds):
                sys.exit("error: %s has a seed twice: %s" % (name, sorted(seeds)))
            trials.sort(key=lambda t: t["seed"])
        merged.update(pick_place_summary(per_object, first["controller"]))
    elif first["experiment"] == "ablation":
        trials = [t for r in runs for t in r["trials"]]
        keys = [(t["object"], t.get("seed")) for t in trials]
        if None in (k[1] for k in keys) or len(set(keys)) != len(keys):
            sys.exit("error: trials without a seed or with one twice")
        merged.update(ablation_summary(trials, first["variant"], first["base"], first["controller"]))
    else:
        sys.exit("error: merge_trials.py merges pick-place and ablation results, not %s" % first["experiment"])
    with open(out_path, "w") as f:
        json.dump(merged, f)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
