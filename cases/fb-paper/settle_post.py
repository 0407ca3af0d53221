#!/usr/bin/python3
"""Settled bed of the FB (cases/fb-paper, DEM only): solid-fraction profile in z and the bed
height; appended to run_info.txt (key=value) for the coupled run, plus profile.csv and
settle.png in the run folder.

Solid fraction: bins in z of --bin (default d/4) over the box cross-section W x D, each
sphere's volume split over the bins by 552 sample points (cases/rfb-dem/postprocess.py).
Bed height H_bed: the plateau phi_p is the median of the bins above half the largest bin; H_bed
is the height where the profile last falls through phi_p / 2, interpolated between bin centres.
Also written: the equivalent height V_s / (W D phi_p) of a uniform bed, the highest centre,
and the kinetic energy at the end of the settle (from log.liggghts).

  settle_post.py RUN [--bin 0.0005]
"""
import argparse
import math
import os
import re

import numpy as np

from rfbcoating import params as paper_params
from rfbcoating.results import save_figure
from rfbcoating.bed import sphere_samples
from rfbcoating.liggghts import loop_times, read_dump
from rfbcoating.runs import read_run_info


def z_profile(z, radius, top, width):
    edges = np.arange(0.0, top + width, width)
    samples = sphere_samples()
    solid = np.zeros(len(edges) - 1)
    volume = 4.0 / 3.0 * math.pi * radius ** 3
    for start in range(0, len(z), 2000):
        sl = slice(start, start + 2000)
        pz = (z[sl, None] + radius[sl, None] * samples[None, :, 2]).ravel()
        w = np.repeat(volume[sl] / len(samples), len(samples))
        idx = np.clip(np.searchsorted(edges, pz, side="right") - 1, 0, len(solid) - 1)
        solid += np.bincount(idx, weights=w, minlength=len(solid))
    return edges, solid


def bed_height(edges, phi):
    centres = 0.5 * (edges[1:] + edges[:-1])
    plateau = float(np.median(phi[phi > 0.5 * phi.max()]))
    half = 0.5 * plateau
    above = np.nonzero(phi >= half)[0]
    k = int(above[-1])
    if k + 1 >= len(phi):
        return float(centres[-1]), plateau
    z0, z1, p0, p1 = centres[k], centres[k + 1], phi[k], phi[k + 1]
    return float(z0 + (p0 - half) / (p0 - p1) * (z1 - z0)), plateau


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--bin", type=float, default=0.0005)
    a = ap.parse_args()
    p = paper_params.read()
    info = read_run_info(a.run)
    depth = float(info["depth"])
    W = 2.0 * p["R"]
    b = read_dump(os.path.join(a.run, "bed_settled.dump"))
    top = float(b["z"].max() + b["radius"].max()) + 0.002
    edges, solid = z_profile(b["z"], b["radius"], top, a.bin)
    phi = solid / (W * depth * a.bin)
    H, plateau = bed_height(edges, phi)
    vs = float((4.0 / 3.0 * math.pi * b["radius"] ** 3).sum())
    with open(os.path.join(a.run, "profile.csv"), "w") as f:
        f.write("z_lo,z_hi,z_mid,solid_fraction\n")
        for k in range(len(phi)):
            f.write("%.6g,%.6g,%.6g,%.6g\n" % (edges[k], edges[k + 1], 0.5 * (edges[k] + edges[k + 1]), phi[k]))
    ke = None
    log = os.path.join(a.run, "log.liggghts")
    if os.path.exists(log):
        rows = [l.split() for l in open(log) if re.match(r"^\s*\d+\s+[0-9.eE+-]+\s+[0-9.eE+-]+\s+[0-9.eE+-]+\s+\d+\s", l)]
        if rows:
            ke = float(rows[-1][5])
    loops = loop_times(log)
    out = {"N": len(b["z"]), "bed_height": "%.6g" % H, "bed_height_equivalent": "%.6g" % (vs / (W * depth * plateau)),
           "plateau_solid_fraction": "%.4f" % plateau, "top_centre": "%.6g" % float(b["z"].max()),
           "kinetic_energy_final": "%.4g" % ke if ke is not None else "n/a"}
    if loops:
        out["wall_settle_s"] = "%.1f" % loops[0][0]
    with open(os.path.join(a.run, "run_info.txt"), "a") as f:
        for k, v in out.items():
            f.write("%s=%s\n" % (k, v))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(9, 4.5), gridspec_kw={"width_ratios": [1, 2]})
        ax.plot(phi, 0.5 * (edges[1:] + edges[:-1]) * 1e3, "b-")
        ax.axhline(H * 1e3, color="k", ls="--", label="H_bed %.1f mm" % (H * 1e3))
        ax.set_xlabel("solid fraction")
        ax.set_ylabel("z (mm)")
        ax.legend()
        slab = np.abs(b["y"]) < 0.5 * min(depth, 0.006)
        ax2.scatter(b["x"][slab] * 1e3, b["z"][slab] * 1e3, s=2, c="C0")
        ax2.set_aspect("equal")
        ax2.set_xlabel("x (mm)")
        ax2.set_title("settled bed, |y| < %.0f mm" % (0.5e3 * min(depth, 0.006)), fontsize=10)
        fig.tight_layout()
        save_figure(fig, os.path.join(a.run, "settle.png"), dpi=110)
        plt.close(fig)
    except ImportError:
        pass
    print("settle_post: N %d, bed height %.2f mm (uniform-equivalent %.2f mm), plateau %.3f, final KE %s J"
          % (out["N"], H * 1e3, float(out["bed_height_equivalent"]) * 1e3, plateau, out["kinetic_energy_final"]))


if __name__ == "__main__":
    main()
