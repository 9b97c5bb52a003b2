"""Aggregates of repeated mission trials, shared by scripts/experiment (pick-place, ablation)
and scripts/merge_trials.py (one table row from runs over consecutive seed ranges)."""
import math
import statistics


def pick_place_summary(per_object_trials, controller):
    """Task 1: {object: [trial, ...]} -> success rate, position RMSE mean/std over all trials
    (a crashed trial counts as failed and has no RMSE), per object."""
    per_object, rmse, ok, n = {}, [], 0, 0
    for name, trials in per_object_trials.items():
        finite = [t["pos_rmse_m"] for t in trials if not math.isnan(t.get("pos_rmse_m", float("nan")))]
        placed = sum(1 for t in trials if t.get("success"))
        n += len(trials)
        ok += placed
        rmse += finite
        per_object[name] = {"success_rate": placed / len(trials),
                            "pos_rmse_m": statistics.mean(finite) if finite else float("nan"),
                            "trials": trials}
    return {"success_rate": ok / n, "trials_total": n,
            "pos_rmse_m_mean": statistics.mean(rmse) if rmse else float("nan"),
            "pos_rmse_m_std": statistics.pstdev(rmse) if len(rmse) > 1 else 0.0,
            "controller": controller, "per_object": per_object}


def ablation_summary(trials, variant, base, controller):
    """Table IV: a list of mission trials -> the row's position and attitude errors."""
    out = {k: statistics.mean(t[k] for t in trials) for k in ("pos_rmse_m", "att_rmse_rad")}
    out["pos_max_m"] = max(t["pos_max_m"] for t in trials)
    out["att_max_rad"] = max(t["att_max_rad"] for t in trials)
    out["success_rate"] = sum(1 for t in trials if t.get("success")) / len(trials)
    # The same errors on the windows of equal length (reference moving + 1 s), when recorded.
    if all("moving" in t for t in trials):
        out["moving"] = {k: statistics.mean(t["moving"][k] for t in trials) for k in ("pos_rmse_m", "att_rmse_rad")}
        out["moving"]["samples"] = statistics.mean(t["moving"]["samples"] for t in trials)
    out.update({"variant": variant, "base": base, "controller": controller, "trials": trials})
    return out
