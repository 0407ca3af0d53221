#!/usr/bin/python3
"""Post-processing of one cases/rfb-dem run folder.

Reads  bed_spunup.dump (write_dump after the spin-up), coating.csv (fix spray/coating or the
       stock fallback), log.liggghts, run_info.txt (written by Allrun)
Writes profile.csv    radial solid-fraction profile of the spun-up bed
       coating_cv.png Cv(t) and the never-coated fraction during coating (paper eq. 19, Fig. 9)
       summary.txt / summary.json

Radial solid fraction: bins in r = sqrt(x^2 + z^2) (distance from the vessel axis, the same in
both frames); the solid volume of each sphere is split over the bins by a fixed set of 552
sample points filling the sphere evenly, so the profile is smooth and the bins sum to the
total particle volume exactly; solid fraction = solid volume / (pi (r2^2 - r1^2) depth).

Inner bed radius r_in: the plateau solid fraction phi_p is the median of the bins holding more
than half the largest bin value (the bed's interior, robust to the layering at the wall); r_in
is the smallest radius where the profile reaches phi_p / 2, interpolated linearly between bin
centres. Also reported: the equivalent radius r_eq of a uniform bed at phi_p holding the same
solid volume, R^2 - r_eq^2 = V_s / (pi depth phi_p). Bed thickness = R - r_in.
"""
import argparse
import csv
import json
import math
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "common"))
import paper_params  # noqa: E402


def read_dump(path):
    """Columns of a LIGGGHTS text dump (one snapshot) as a dict of arrays."""
    with open(path) as f:
        lines = f.readlines()
    for i, line in enumerate(lines):
        if line.startswith("ITEM: ATOMS"):
            names = line.split()[2:]
            data = np.loadtxt(lines[i + 1:], ndmin=2)
            return {n: data[:, k] for k, n in enumerate(names)}
    raise RuntimeError("%s: no ITEM: ATOMS section" % path)


def sphere_samples(n=10):
    """Cell centres of an n^3 grid over [-1, 1]^3 that lie in the unit sphere (552 for n=10)."""
    g = (np.arange(n) + 0.5) / n * 2.0 - 1.0
    X, Y, Z = np.meshgrid(g, g, g, indexing="ij")
    pts = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
    return pts[(pts ** 2).sum(axis=1) <= 1.0]


def radial_profile(x, z, radius, depth, R, width):
    """Bin edges and solid fraction per annular bin from the axis to R."""
    edges = np.arange(0.0, R + 0.5 * width, width)
    if edges[-1] < R:
        edges = np.append(edges, R)
    edges[-1] = R
    samples = sphere_samples()
    solid = np.zeros(len(edges) - 1)
    volume = 4.0 / 3.0 * math.pi * radius ** 3
    for start in range(0, len(x), 2000):
        sl = slice(start, start + 2000)
        px = x[sl, None] + radius[sl, None] * samples[None, :, 0]
        pz = z[sl, None] + radius[sl, None] * samples[None, :, 2]
        r = np.hypot(px, pz).ravel()
        w = np.repeat(volume[sl] / len(samples), len(samples))
        idx = np.clip(np.searchsorted(edges, r, side="right") - 1, 0, len(solid) - 1)
        solid += np.bincount(idx, weights=w, minlength=len(solid))
    annulus = math.pi * (edges[1:] ** 2 - edges[:-1] ** 2) * depth
    return edges, solid / annulus, solid


def inner_radius(edges, phi):
    """(r_in, phi_plateau): first crossing of phi_plateau / 2 from the axis outward."""
    centres = 0.5 * (edges[1:] + edges[:-1])
    interior = phi > 0.5 * phi.max()
    plateau = float(np.median(phi[interior]))
    half = 0.5 * plateau
    above = np.nonzero(phi >= half)[0]
    k = int(above[0])
    if k == 0:
        return float(centres[0]), plateau
    r0, r1, p0, p1 = centres[k - 1], centres[k], phi[k - 1], phi[k]
    return float(r0 + (half - p0) / (p1 - p0) * (r1 - r0)), plateau


def analyse_bed(dump, depth, R, width):
    b = read_dump(dump)
    edges, phi, solid = radial_profile(b["x"], b["z"], b["radius"], depth, R, width)
    r_in, plateau = inner_radius(edges, phi)
    vs = float((4.0 / 3.0 * math.pi * b["radius"] ** 3).sum())
    r_eq = math.sqrt(max(R ** 2 - vs / (math.pi * depth * plateau), 0.0))
    return {"edges": edges, "phi": phi, "solid": solid, "r_in": r_in, "plateau": plateau,
            "r_eq": r_eq, "solid_volume": vs, "N": int(len(b["x"])),
            "r_centre_min": float(np.hypot(b["x"], b["z"]).min())}


def read_run_info(run):
    info = {}
    path = os.path.join(run, "run_info.txt")
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                if "=" in line:
                    k, v = line.rstrip("\n").split("=", 1)
                    info[k.strip()] = v.strip()
    return info


def loop_times(log):
    """[(seconds, procs, steps, atoms)] from the 'Loop time of' lines of a LIGGGHTS log."""
    out = []
    if not os.path.exists(log):
        return out
    pat = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
    with open(log) as f:
        for line in f:
            m = pat.search(line)
            if m:
                out.append((float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))))
    return out


def read_coating(path):
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return None
    cols = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    return cols


def plot_cv(coat, t0, png, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t = coat["time"] - t0
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(t, coat["Cv"], "b-", lw=1.5, label="Cv (eq. 19)")
    ax.set_xlabel("coating time [s]")
    ax.set_ylabel("variation coefficient Cv [-]", color="b")
    ax.set_ylim(bottom=0)
    ax.set_xlim(left=0)
    ax.grid(alpha=0.3)
    ax2 = ax.twinx()
    ax2.plot(t, coat["uncoatedFraction"], "r--", lw=1.2, label="never coated")
    ax2.set_ylabel("fraction never coated [-]", color="r")
    ax2.set_ylim(0, 1)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="run folder")
    ap.add_argument("--bin", type=float, default=0.0005, help="radial bin width, m (default d/4)")
    args = ap.parse_args()
    run = args.run
    p = paper_params.read()
    info = read_run_info(run)
    depth = float(info.get("depth", p["depth0"]))
    R = p["R"]

    summary = {k: info[k] for k in info}
    bed = analyse_bed(os.path.join(run, "bed_spunup.dump"), depth, R, args.bin)
    with open(os.path.join(run, "profile.csv"), "w") as f:
        f.write("r_lo,r_hi,r_mid,solid_fraction,solid_volume\n")
        e = bed["edges"]
        for k in range(len(bed["phi"])):
            f.write("%.6g,%.6g,%.6g,%.6g,%.6g\n" % (e[k], e[k + 1], 0.5 * (e[k] + e[k + 1]),
                                                    bed["phi"][k], bed["solid"][k]))
    summary.update({"N": bed["N"], "inner_bed_radius": bed["r_in"], "bed_thickness": R - bed["r_in"],
                    "plateau_solid_fraction": bed["plateau"], "equivalent_inner_radius": bed["r_eq"],
                    "innermost_centre_radius": bed["r_centre_min"], "profile_bin": args.bin})

    loops = loop_times(os.path.join(run, "log.liggghts"))
    if loops:
        summary["wall_spinup_s"] = loops[0][0]
        summary["us_per_particle_step_spinup"] = loops[0][0] * loops[0][1] / max(loops[0][2] * loops[0][3], 1) * 1e6
    if len(loops) > 1:
        summary["wall_coating_s"] = loops[1][0]

    coat = read_coating(os.path.join(run, "coating.csv"))
    if coat is not None:
        t0 = float(info.get("spinup", 0.0))
        last = {k: float(v[-1]) for k, v in coat.items()}
        summary.update({"coating_time": last["time"] - t0, "final_Cv": last["Cv"],
                        "final_mean_Cm": last["meanCoating"], "final_uncoated_fraction": last["uncoatedFraction"],
                        "mean_circulation_time": last["meanCirculationTime"], "zone_entries": last["entries"]})
        title = "RFB DEM only, %s frame, %s G, N = %d" % (info.get("frame", "?"), info.get("G", "?"), bed["N"])
        plot_cv(coat, t0, os.path.join(run, "coating_cv.png"), title)

    with open(os.path.join(run, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1, sort_keys=True)
    lines = ["RFB DEM-only run: %s" % os.path.abspath(run)]
    for k in ["variant", "frame", "N", "G", "omega", "spinup", "coat", "np", "liggghts", "coating_model"]:
        if k in summary:
            lines.append("  %-28s %s" % (k, summary[k]))
    lines.append("spun-up bed (bed_spunup.dump, profile.csv):")
    lines.append("  %-28s %.5f m" % ("inner bed radius (phi_p/2)", bed["r_in"]))
    lines.append("  %-28s %.5f m" % ("bed thickness R - r_in", R - bed["r_in"]))
    lines.append("  %-28s %.4f" % ("plateau solid fraction", bed["plateau"]))
    lines.append("  %-28s %.5f m" % ("equivalent inner radius", bed["r_eq"]))
    lines.append("  %-28s %.5f m" % ("innermost particle centre", bed["r_centre_min"]))
    if coat is not None:
        lines.append("coating (coating.csv, coating_cv.png), no gas:")
        lines.append("  %-28s %.4g s" % ("coating time", summary["coating_time"]))
        lines.append("  %-28s %.4f" % ("final Cv", summary["final_Cv"]))
        lines.append("  %-28s %.4f" % ("never-coated fraction", summary["final_uncoated_fraction"]))
        lines.append("  %-28s %.4g s" % ("mean circulation time", summary["mean_circulation_time"]))
    if loops:
        lines.append("cost:")
        lines.append("  %-28s %.1f s (%.3f us per particle-step x ranks)" % (
            "spin-up loop", summary["wall_spinup_s"], summary["us_per_particle_step_spinup"]))
        if "wall_coating_s" in summary:
            lines.append("  %-28s %.1f s" % ("coating loop", summary["wall_coating_s"]))
    text = "\n".join(lines) + "\n"
    with open(os.path.join(run, "summary.txt"), "w") as f:
        f.write(text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
