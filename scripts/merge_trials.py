#!/usr/bin/env python3
"""merge_trials.py [--replace] OUT.json IN.json [IN.json ...]: one pick-place or ablation result
from runs of the same experiment over consecutive seed ranges (e.g. `--trials 10 --seed 1` and
`--trials 10 --seed 11` equal `--trials 20 --seed 1`, the same seed giving the same trial).
Refuses inputs of different experiments, controllers or variants, or with a seed twice; with
--replace a later input's trial replaces an earlier one of the same object and seed instead (a
seed range run again at a newer commit). Runs of one object each join into a run of them all
(object null, as a run without --object). Each trial keeps the commit of the run it came from."""
import json
import sys

from trial_stats import ablation_summary, pick_place_summary


def collect(runs, trials_of, replace):
    """{(object, seed): trial} over the runs in input order, each trial stamped with its run's
    commit; a later trial of a key takes the earlier one's place with replace, else it is an error."""
    kept = {}
    for r in runs:
        for obj, t in trials_of(r):
            if t.get("seed") is None:
                sys.exit("error: a trial of %s has no seed" % obj)
            key = (obj, t["seed"])
            if key in kept and not replace:
                sys.exit("error: %s has a seed twice: %d (--replace lets the later run win)" % key)
            kept[key] = dict(t, commit=t.get("commit", r["commit"]))
    return kept


def main(out_path, paths, replace=False):
    runs = []
    for p in paths:
        with open(p) as f:
            runs.append(json.load(f))
    first = runs[0]
    same = ("experiment", "controller", "variant", "base")
    for r, p in zip(runs, paths):
        for k in same:
            if r.get(k) != first.get(k):
                sys.exit("error: %s has %s = %r, %s has %r" % (p, k, r.get(k), paths[0], first.get(k)))
    merged = {"experiment": first["experiment"], "seed": min(r["seed"] for r in runs),
              "controller": first["controller"],
              "object": first.get("object") if all(r.get("object") == first.get("object") for r in runs) else None,
              "merged_from": [r["seed"] for r in runs]}
    if first["experiment"] == "pick-place":
        kept = collect(runs, lambda r: ((name, t) for name, o in r["per_object"].items() for t in o["trials"]), replace)
        per_object = {}
        for (name, _), t in kept.items():
            per_object.setdefault(name, []).append(t)
        for trials in per_object.values():
            trials.sort(key=lambda t: t["seed"])
        merged.update(pick_place_summary(per_object, first["controller"]))
    elif first["experiment"] == "ablation":
        trials = list(collect(runs, lambda r: ((t.get("object"), t) for t in r["trials"]), replace).values())
        merged.update(ablation_summary(trials, first["variant"], first["base"], first["controller"]))
    else:
        sys.exit("error: merge_trials.py merges pick-place and ablation results, not %s" % first["experiment"])
    trials = ([t for o in merged["per_object"].values() for t in o["trials"]] if "per_object" in merged
              else merged["trials"])
    merged["commit"] = ",".join(sorted({c for t in trials for c in t["commit"].split(",")}))
    with open(out_path, "w") as f:
        json.dump(merged, f)


if __name__ == "__main__":
    args = sys.argv[1:]
    replace = "--replace" in args
    args = [a for a in args if a != "--replace"]
    if len(args) < 2:
        sys.exit(__doc__)
    main(args[0], args[1:], replace)
