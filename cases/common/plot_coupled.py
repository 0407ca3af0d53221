#!/usr/bin/python3
"""Plots of a coupled RFB run: bed pressure drop against the fully fluidized value, the
coefficient of variation of the coating mass Cv(t) (paper eq. 19), where the particles are
(radial percentiles over time, and how many sit on the bag filter: a bed blown onto the filter
shows here first), bubbling (share of the settled bed's cells with voidage above 0.8, the
paper's Ergun / Wen-Yu switch) and a voidage map. Writes pressure_drop.png, coating_cv.png,
bed_radius.png, voidage_map.png and summary.txt into the run folder.
Needs the cell centres in 0/C (postProcess -func writeCellCentres -time 0, done by the driver)."""
import argparse
import csv
import math
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from rfbcoating import circulation  # noqa: E402
from rfbcoating.results import save_figure  # noqa: E402
from rfbcoating.liggghts import read_dump  # noqa: E402
from rfbcoating.openfoam import read_field, read_pressure_drop  # noqa: E402
from rfbcoating.bed_load import turning_load  # noqa: E402
from rfbcoating.params import read as paper_parameters  # noqa: E402
from rfbcoating.runs import read_coupled_case  # noqa: E402

R_VESSEL, BED_INNER, BUBBLE = 0.06, 0.048, 0.8  # m; settled bed's inner radius; voidage of a bubble cell


def bed_radius(run, case, lines):
    """Radial percentiles of the particle centres over time, from the text dumps."""
    folder = os.path.join(run, "VTK-particles")
    dumps = sorted((int(f.split("_")[1].split(".")[0]), f) for f in os.listdir(folder)
                   if f.startswith("particles_") and f.endswith(".txt") and "final" not in f)
    if not dumps:
        return
    near = case["filterRadius"] + 0.005
    t, p10, p50, on_filter = [], [], [], []
    for step, name in dumps:
        d = read_dump(os.path.join(folder, name))
        r = sorted(math.hypot(x, z) for x, z in zip(d["x"], d["z"]))
        t.append((step - dumps[0][0]) * case["demTimeStep"])
        p10.append(r[len(r) // 10]); p50.append(r[len(r) // 2])
        on_filter.append(100.0 * sum(1 for x in r if x < near) / len(r))
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t, [1e3 * x for x in p10], label="10 % of the particles inside")
    ax.plot(t, [1e3 * x for x in p50], label="median")
    ax.axhline(1e3 * case["filterRadius"], color="k", ls="--", label="bag filter")
    ax.set_xlabel("t (s)"); ax.set_ylabel("radius (mm)")
    ax2 = ax.twinx()
    ax2.plot(t, on_filter, color="C3", lw=0.8, label="within 5 mm of the filter")
    ax2.set_ylabel("particles within 5 mm of the filter (%)", color="C3")
    ax.legend(loc="lower left", fontsize=8)
    fig.tight_layout(); save_figure(fig, os.path.join(run, "bed_radius.png"), dpi=120)
    lines.append(f"particle radius at the end: 10 % inside {1e3 * p10[-1]:.1f} mm, median {1e3 * p50[-1]:.1f} mm; "
                 f"within 5 mm of the filter: {on_filter[-1]:.1f} % (most {max(on_filter):.1f} %)")


def bubbling(run, case, lines):
    """Share of the settled bed's cells (r > BED_INNER) with voidage above BUBBLE per write time,
    and a voidage map (mid-depth layer) at the last one."""
    centres_file = os.path.join(run, "0", "C")
    if not os.path.exists(centres_file):
        lines.append("bubbling: no cell centres (0/C), skipped")
        return
    centres = read_field(centres_file)
    times = sorted((d for d in os.listdir(run) if re.fullmatch(r"[0-9.]+(e-?[0-9]+)?", d) and float(d) > 0
                    and os.path.exists(os.path.join(run, d, "voidage"))), key=float)
    if not times:
        return
    radius = [math.hypot(c[0], c[2]) for c in centres]
    bed = [k for k, r in enumerate(radius) if r > BED_INNER]
    share = []
    for time in times:
        eps = read_field(os.path.join(run, time, "voidage"), len(centres))
        share.append(100.0 * sum(1 for k in bed if eps[k] > BUBBLE) / len(bed))
    late = share[len(share) // 2:]
    lines.append(f"bubble cells (voidage > {BUBBLE}) in the settled bed region r > {BED_INNER} m: "
                 f"{sum(late) / len(late):.1f} % over the second half (min {min(late):.1f}, max {max(late):.1f} %)")
    ys = sorted(set(round(c[1], 9) for c in centres))
    mid = ys[len(ys) // 2]
    layer = [k for k, c in enumerate(centres) if round(c[1], 9) == mid]
    eps = read_field(os.path.join(run, times[-1], "voidage"), len(centres))
    # the annulus is structured: rings x sectors; edges halfway between centres, the filter and R outside
    rings = sorted(set(round(radius[k], 9) for k in layer))
    sectors = sorted(set(round(math.atan2(centres[k][2], centres[k][0]), 9) for k in layer))
    grid = [[float("nan")] * len(sectors) for _ in rings]
    for k in layer:
        grid[rings.index(round(radius[k], 9))][sectors.index(round(math.atan2(centres[k][2], centres[k][0]), 9))] = eps[k]
    r_edges = [case["filterRadius"]] + [0.5 * (a + b) for a, b in zip(rings, rings[1:])] + [R_VESSEL]
    step = 2 * math.pi / len(sectors)
    t_edges = [sectors[0] - 0.5 * step + step * j for j in range(len(sectors) + 1)]
    fig = plt.figure(figsize=(5.5, 5))
    ax = fig.add_subplot(projection="polar")
    ax.grid(False)
    sc = ax.pcolormesh(t_edges, [1e3 * r for r in r_edges], grid, cmap="viridis", vmin=0.3, vmax=1.0, shading="flat")
    ax.set_ylim(0, 1e3 * R_VESSEL)
    ax.set_title(f"voidage at t = {times[-1]} s (mid-depth)", fontsize=9)
    fig.colorbar(sc, ax=ax, label="voidage", shrink=0.8)
    fig.tight_layout(); save_figure(fig, os.path.join(run, "voidage_map.png"), dpi=120)


def paper_circulation(run, period):
    """The paper's estimator on the 100 tracked particles (rfbcoating.circulation)."""
    path = os.path.join(run, "VTK-particles", "tracked.txt")
    case = read_coupled_case(run)
    if not os.path.exists(path):
        return ["paper's circulation estimator: no VTK-particles/tracked.txt, skipped"]
    times, cms, _ = circulation.read_tracked(path, case["demTimeStep"])
    s = circulation.summary(times, cms, period=period)
    return [f"mean circulation time (paper's estimator: {s['particles']} particles sampled every "
            f"{1e3 * s['sampling_s']:.2g} ms, re-entries within {1e3 * s['gap_s']:.3g} ms merged) {s['mean_s']:.4g} s = "
            f"{s['mean_over_period']:.3f} vessel periods; median {s['median_s']:.4g} s; {s['intervals']} intervals; "
            f"{s['never_in_zone']} of the tracked particles never in the zone"]


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("run")
    p.add_argument("--u0", type=float, required=True)
    p.add_argument("--omega", type=float, required=True)
    a = p.parse_args()
    post = os.path.join(a.run, "postProcessing")
    t, dp = (list(x) for x in read_pressure_drop(os.path.join(post, "pressureDrop.dat")))
    if not t:
        sys.exit("plot_coupled.py: no pressure drop rows")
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
    save_figure(fig, os.path.join(a.run, "pressure_drop.png"), dpi=120)
    coating = os.path.join(post, "coating.csv")
    lines = []
    if os.path.exists(coating):
        with open(coating) as f:
            data = list(csv.DictReader(f))
        spray_on = read_coupled_case(a.run)["sprayOn"]
        data = [r for r in data if float(r["time"]) >= spray_on - 1e-9]  # before it nothing is coated
        if not data:
            lines.append(f"coating: the spray opens at t = {read_coupled_case(a.run)['coatStart']:g} s of the "
                         "coupled run, after this run's end")
        if data:
            fig, ax = plt.subplots(figsize=(7, 4))
            ax.plot([float(r["time"]) - spray_on for r in data], [float(r["Cv"]) for r in data])
            ax.set_xlabel("coating time (s, from the spray start)")
            ax.set_ylabel("Cv of C_m (eq. 19)")
            fig.tight_layout()
            save_figure(fig, os.path.join(a.run, "coating_cv.png"), dpi=120)
            last = data[-1]
            period = 2 * math.pi / a.omega
            exact = float(last["meanCirculationTime"])
            lines += [f"spray on from t = {read_coupled_case(a.run)['coatStart']:g} s of the coupled run; coating time "
                      f"{float(last['time']) - spray_on:.4g} s",
                      f"final Cv {last['Cv']}", f"never coated {last['uncoatedFraction']}",
                      f"mean circulation time (every DEM step, every re-entry) {exact:.4g} s = "
                      f"{exact / period:.3f} vessel periods ({period:.4g} s)", f"entries {last['entries']}"]
            lines += paper_circulation(a.run, period)
    late = [d for ti, d in zip(t, dp) if ti >= 0.5 * t[-1]]
    mean_late = sum(late) / len(late)
    lines = [f"u0 {a.u0} m/s, omega {a.omega} rad/s",
             f"pressure drop, mean over the second half: {mean_late:.1f} Pa; fully fluidized {full:.1f} Pa "
             f"(ratio {mean_late / full:.3f})"] + lines
    case = read_coupled_case(a.run)
    load = turning_load(a.run, case, a.omega, 0.5 * t[-1])
    if load:
        # the reference for the drop: what the bed as it turns needs (rfbcoating.bed_load)
        lines.insert(2, f"fully fluidized as the bed turns (dumps of the second half): {load['full']:.1f} Pa "
                        f"(drop ratio {mean_late / load['full']:.3f}); the bed runs {load['slip']:+.3f} m/s ahead of "
                        f"the vessel (at the vessel's rate its load is {load['at_vessel_rate']:.1f} Pa)")
    bed_radius(a.run, case, lines)
    bubbling(a.run, case, lines)
    summary = os.path.join(a.run, "summary.txt")
    with open(summary + ".tmp", "w") as f:  # whole or not at all
        f.write("\n".join(lines) + "\n")
    os.replace(summary + ".tmp", summary)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
