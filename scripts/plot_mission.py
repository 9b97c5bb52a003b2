#!/usr/bin/env python3
"""Plots of one grasp mission (make demo): the system mass and principal moments of inertia
estimated over time against the simulator's truth, and the position tracking error.
Usage: plot_mission.py RECORD.json OUT_PREFIX  (writes OUT_PREFIX_inertia.png, _tracking.png)"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main(record, prefix):
    d = json.load(open(record))
    t = np.array(d["t"])
    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax[0].plot(t, d["mass_true"], "k--", label="truth")
    ax[0].plot(t, d["mass_est"], "C0", label="estimate $\\hat m_t$")
    ax[0].set_ylabel("system mass [kg]")
    je, jt = np.array(d["inertia_est"]), np.array(d["inertia_true"])
    for k, name in enumerate(("$J_1$", "$J_2$", "$J_3$")):
        ax[1].plot(t, jt[:, k], "k--", lw=0.8)
        ax[1].plot(t, je[:, k], "C%d" % (k + 1), label=name)
    ax[1].set_ylabel("principal MoI [kg m$^2$]")
    ax[1].set_xlabel("time [s]")
    if d.get("contact_s") is not None:
        for a in ax:
            a.axvline(d["contact_s"], color="gray", lw=0.8, ls=":")
    ax[0].legend(loc="best")
    ax[1].legend(loc="best", ncol=3)
    ax[0].set_title("system inertia: pre-sensed, then adapted after the grasp (dotted: contact)")
    fig.tight_layout()
    fig.savefig(prefix + "_inertia.png", dpi=110)

    tr = d["track"]
    if tr:
        tt = np.array([x[0] for x in tr])
        err = np.array([np.subtract(x[1], x[2]) for x in tr])
        fig, ax = plt.subplots(figsize=(8, 3.5))
        for k, name in enumerate("xyz"):
            ax.plot(tt, err[:, k], label="e_" + name)
        ax.plot(tt, np.linalg.norm(err, axis=1), "k", lw=0.8, label="|e|")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("position error [m]")
        ax.set_title("tracking error over the mission (IAGS + DOB)")
        ax.legend(loc="best", ncol=4)
        fig.tight_layout()
        fig.savefig(prefix + "_tracking.png", dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
