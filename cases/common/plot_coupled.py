#!/usr/bin/env python3
"""Plots of a coupled RFB run: bed pressure drop against the fully fluidized value, and the
coefficient of variation of the coating mass Cv(t) (paper eq. 19). Writes PNGs and
summary.txt into the run folder."""
import argparse
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("run")
    p.add_argument("--u0", type=float, required=True)
    p.add_argument("--omega", type=float, required=True)
    a = p.parse_args()
    post = os.path.join(a.run, "postProcessing")
    rows = [l.split() for l in open(os.path.join(post, "pressureDrop.dat")) if not l.startswith("#")]
    if not rows:
        sys.exit("plot_coupled.py: no pressure drop rows")
    t = [float(r[0]) for r in rows]
    dp = [float(r[1]) for r in rows]
    # fully fluidized (the bed's whole weight in the centrifugal field):
    # (1 - eps)(rho_p - rho_f) omega^2 (R^2 - r_i^2) / 2 with eps = 0.4, r_i = 0.048 m
    full = 0.6 * (1373 - 1.205) * a.omega ** 2 * (0.06 ** 2 - 0.048 ** 2) / 2
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t, dp, label="cfdDemFoam, inlet - outlet")
    ax.axhline(full, color="k", ls="--", label=f"fully fluidized {full:.0f} Pa")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("pressure drop (Pa)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.run, "pressure_drop.png"), dpi=120)
    coating = os.path.join(post, "coating.csv")
    lines = []
    if os.path.exists(coating):
        with open(coating) as f:
            data = list(csv.DictReader(f))
        if data:
            fig, ax = plt.subplots(figsize=(7, 4))
            ax.plot([float(r["time"]) for r in data], [float(r["Cv"]) for r in data])
            ax.set_xlabel("t (s)")
            ax.set_ylabel("Cv of C_m (eq. 19)")
            fig.tight_layout()
            fig.savefig(os.path.join(a.run, "coating_cv.png"), dpi=120)
            last = data[-1]
            lines += [f"final Cv {last['Cv']}", f"never coated {last['uncoatedFraction']}",
                      f"mean circulation time {last['meanCirculationTime']} s", f"entries {last['entries']}"]
    late = [d for ti, d in zip(t, dp) if ti >= 0.5 * t[-1]]
    mean_late = sum(late) / len(late)
    lines = [f"u0 {a.u0} m/s, omega {a.omega} rad/s",
             f"pressure drop, mean over the second half: {mean_late:.1f} Pa; fully fluidized {full:.1f} Pa "
             f"(ratio {mean_late / full:.3f})"] + lines
    open(os.path.join(a.run, "summary.txt"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
