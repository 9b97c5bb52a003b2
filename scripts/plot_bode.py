#!/usr/bin/env python3
"""Bode plot of the rate loop's mu-critical open loop per axis (Eq. 13b), with the crossover and
phase margin marked, and mu over [1, 600] rad/s. Input: `flyaware margins --bode true` JSON."""
import json
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(src, out):
    data = json.load(open(src))
    fig, ax = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for i, (name, a) in enumerate(data["axes"].items()):
        b = a["bode"]
        line, = ax[0].semilogx(b["freq_rad_s"], b["magnitude_db"], label="%s (K_k/J ratio %.2f)" % (name, a["critical_gain_ratio"]))
        phase = np.degrees(np.unwrap(np.radians(b["phase_deg"])))
        ax[1].semilogx(b["freq_rad_s"], phase, color=line.get_color())
        ax[2].semilogx(b["freq_rad_s"], b["mu"], color=line.get_color(), label="%s: peak %.3f" % (name, a["mu_peak"]))
        wc, pm = a["critical_crossover_rad_s"], a["critical_phase_margin_deg"]
        if 1.0 <= wc <= 600.0:
            ax[0].axvline(wc, color=line.get_color(), ls=":", lw=1)
            ax[1].annotate("PM %.1f deg @ %.1f rad/s" % (pm, wc), (wc, pm - 180.0), color=line.get_color(),
                           textcoords="offset points", xytext=(6, -12 - 12 * i), fontsize=8)  # below the point, a line each
            ax[1].plot([wc, wc], [-180.0, pm - 180.0], color=line.get_color(), lw=2)
    ax[0].axhline(0.0, color="k", lw=0.8)
    ax[1].axhline(-180.0, color="k", lw=0.8)
    ax[2].axhline(1.0, color="r", lw=0.8, ls="--")
    ax[0].set_ylabel("|L| [dB]")
    ax[1].set_ylabel("angle L [deg]")
    ax[2].set_ylabel("mu")
    ax[2].set_xlabel("frequency [rad/s]")
    ax[0].legend(fontsize=8)
    ax[2].legend(fontsize=8)
    ax[0].set_title("Rate loop, mu-critical case: worst PM %.1f deg at %.1f rad/s, mu peak %.3f"
                    % (data["phase_margin_deg"], data["crossover_rad_s"], data["mu_peak"]), fontsize=10)
    for a_ in ax:
        a_.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
