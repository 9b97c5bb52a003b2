#!/usr/bin/env python3
"""Tracking error per controller over the same mission (make bench): the position error norm of
each controller's run against its reference, phases shaded, with each run's RMSE in the legend.
Usage: plot_tracking.py OUT.png LABEL=RECORD.json [LABEL=RECORD.json ...]
(RECORD: the time series scripts/experiment pick-place --record writes.)"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main(out, runs):
    fig, ax = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    phases = None
    for k, (label, path) in enumerate(runs):
        with open(path) as f:
            d = json.load(f)
        tr = d["track"]
        if not tr:
            sys.exit("error: %s has no tracking samples" % path)
        t = np.array([x[0] for x in tr])
        e = np.linalg.norm(np.array([np.subtract(x[1], x[2]) for x in tr]), axis=1)
        rmse = d["result"].get("pos_rmse_m", float("nan"))
        ax[0].plot(t, e, "C%d" % k, lw=0.9, label="%s (RMSE %.4f m)" % (label, rmse))
        ax[1].plot(t, np.abs(np.array([x[1][2] - x[2][2] for x in tr])), "C%d" % k, lw=0.9, label=label)
        if phases is None:
            phases = [(x[0], x[3]) for x in tr]
    # The mission's phases (of the first run) as shaded bands.
    start = 0
    for i in range(1, len(phases) + 1):
        if i == len(phases) or phases[i][1] != phases[start][1]:
            if phases[start][1] in ("transport", "grasp", "place"):
                for a in ax:
                    a.axvspan(phases[start][0], phases[i - 1][0], color="0.9", zorder=0)
                ax[0].text(phases[start][0], ax[0].get_ylim()[1] * 0.95, phases[start][1], fontsize=7, va="top")
            start = i
    ax[0].set_ylabel("|position error| [m]")
    ax[1].set_ylabel("|altitude error| [m]")
    ax[1].set_xlabel("time [s]")
    ax[0].set_title("tracking error per controller, same mission and seed")
    ax[0].legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) < 3 or any("=" not in a for a in sys.argv[2:]):
        sys.exit(__doc__)
    main(sys.argv[1], [a.split("=", 1) for a in sys.argv[2:]])
