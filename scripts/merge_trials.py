#!/usr/bin/env python3
"""merge_trials.py [--replace] OUT.json IN.json [IN.json ...]: one pick-place or ablation result
from runs of the same experiment over consecutive seed ranges (e.g. `--trials 10 --seed 1` and
`--trials 10 --seed 11` equal `--trials 20 --seed 1`, the same seed giving the same trial).
Refuses inputs of different experiments, controllers or variants, or with a seed twice; with
--replace a later input's trial replaces an earlier one of the same object and seed instead (a
seed range run again at a newer commit). Each trial keeps the commit of the run it came from."""
import json
import sys

from trial_stats import ablation_summary, pick_place_summary


def collect(runs, trials_of, replace):
    """{(object, seed): trial} over the runs in order, each trial stamped with its run's commit;
    None if a key comes twice without replace."""
    kept = {}
    for r in runs:
        for obj, t in trials_of(r):
            if t.get("seed") is None:
                return None
            key = (obj, t["seed"])
            if key in kept and not replace:
                return None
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
              "controller": first["controller"], "object": first.get("object"),
              "merged_from": [r["seed"] for r in runs]}
    if first["experiment"] == "pick-place":
        kept = collect(runs, lambda r: ((name, t) for name, o in r["per_object"].items() for t in o["trials"]), replace)
        if kept is None:
            sys.exit("error: a trial without a seed, or an object with a seed twice (--replace to let later runs win)")
        per_object = {}
        for (name, _), t in sorted(kept.items(), key=lambda kv: kv[0][1]):
            per_object.setdefault(name, []).append(t)
        order = [n for r in runs for n in r["per_object"]]
        per_object = {n: per_object[n] for n in dict.fromkeys(order) if n in per_object}
        merged.update(pick_place_summary(per_object, first["controller"]))
    elif first["experiment"] == "ablation":
        kept = collect(runs, lambda r: ((t.get("object"), t) for t in r["trials"]), replace)
        if kept is None:
            sys.exit("error: trials without a seed or with one twice (--replace to let later runs win)")
        trials = [t for _, t in sorted(kept.items(), key=lambda kv: (str(kv[0][0]), kv[0][1]))]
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
