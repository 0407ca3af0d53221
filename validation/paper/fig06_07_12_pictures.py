#!/usr/bin/python3
"""Paper Figs. 6, 7 and 12 are pictures: the bed in 3D (Fig. 6) and in a cross-section (Fig. 7)
with the particles coloured by their coating mass C_m at several coating times, and the FB's
front view (Fig. 12). Drawn headless with matplotlib from a run's particle dumps
(VTK-particles/particles_*.txt: positions and C_m, the same data as the run's VTK dumps) and
its gas voidage (the bubbles: cells above the paper's Ergun / Wen-Yu switch, eps > 0.8).
The RFB is drawn in the lab: the rotating-frame coordinates are turned back by the frame angle,
so that the spray cone (apex on the axis, pointing up) stays at the top as in the paper.
Asserted: bubbles are there (cells with eps > 0.8 in the settled bed region at the last time).
Uses the runs of fig10_cv_G.py (RFB 10 G) and fig13_fb_against_rfb.py (FB), made when missing.

  validation/paper/fig06_07_12_pictures.py [--quick]"""
import math
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import paper_runs as pr  # noqa: E402
from rfbcoating.liggghts import read_dump  # noqa: E402
from rfbcoating.openfoam import read_field  # noqa: E402

BUBBLE = 0.8


def snapshots(folder, count=4):
    """(coating time, positions in the lab, C_m) at `count` dumps spread over the coating time."""
    dt = pr.case_value(folder, "demTimeStep")
    start = pr.case_value(folder, "coatStart", 0.0)
    omega = pr.case_value(folder, "vesselOmega", 0.0)
    rotating = pr.case_value(folder, "labFrame", 1.0) == 0.0
    dumps = sorted((int(f.split("_")[1].split(".")[0]), f) for f in os.listdir(os.path.join(folder, "VTK-particles"))
                   if f.startswith("particles_") and f.endswith(".txt") and "final" not in f)
    coated = [(s, f) for s, f in dumps if (s - dumps[0][0]) * dt > start]
    if len(coated) < count:
        sys.exit(f"fig06_07_12: {folder}: {len(coated)} particle dumps after the spray start, {count} needed")
    picks = [coated[int(k * (len(coated) - 1) / (count - 1))] for k in range(count)]
    out = []
    for step, name in picks:
        t = (step - dumps[0][0]) * dt
        d = read_dump(os.path.join(folder, "VTK-particles", name))
        x, y, z = d["x"], d["y"], d["z"]
        if rotating:
            # fix rotating/frame turns at omega about +y from the spin-up's start (the DEM clock's
            # zero): a frame point is in the lab at R_y(theta) x, theta = omega (clockOrigin + t)
            a = omega * (pr.case_value(folder, "clockOrigin", 0.0) + t)
            x, z = x * math.cos(a) + z * math.sin(a), -x * math.sin(a) + z * math.cos(a)
        out.append((t - start, np.stack([x, y, z], 1), d["f_spray[1]"]))
    return out


def bubble_share(folder, radial):
    """Share of the bed region's cells with eps > BUBBLE at the last write time."""
    times = sorted((d for d in os.listdir(folder) if re.fullmatch(r"[0-9.]+(e-?[0-9]+)?", d) and float(d) > 0
                    and os.path.exists(os.path.join(folder, d, "voidage"))), key=float)
    centres = read_field(os.path.join(folder, "0", "C"))
    eps = read_field(os.path.join(folder, times[-1], "voidage"), len(centres))
    if radial:
        bed = [k for k, c in enumerate(centres) if math.hypot(c[0], c[2]) > 0.048]
    else:
        bed = [k for k, c in enumerate(centres) if c[2] < 0.06]
    return sum(1 for k in bed if eps[k] > BUBBLE) / len(bed), times[-1]


def draw_rfb(folder, out, quick):
    snaps = snapshots(folder)
    vmax = max(float(np.percentile(cm, 99)) for _, _, cm in snaps) or 1.0
    fig = plt.figure(figsize=(14, 7))
    for k, (t, pos, cm) in enumerate(snaps):
        ax = fig.add_subplot(2, 4, k + 1, projection="3d")
        sc = ax.scatter(pos[:, 0], pos[:, 1], pos[:, 2], c=cm, s=2, cmap="viridis", vmin=0, vmax=vmax)
        ax.set_box_aspect((1, 0.3, 1)); ax.set_axis_off()
        ax.set_title(f"Fig. 6: t = {t:.2f} s", fontsize=9)
        ax2 = fig.add_subplot(2, 4, k + 5)
        ax2.scatter(pos[:, 0] * 1e3, pos[:, 2] * 1e3, c=cm, s=3, cmap="viridis", vmin=0, vmax=vmax)
        h = pr.case_value(folder, "coneHeight"); half = math.radians(pr.case_value(folder, "halfAngle"))
        ax2.plot([-h * math.tan(half) * 1e3, 0, h * math.tan(half) * 1e3], [h * 1e3, 0, h * 1e3], "r-", lw=0.8)
        th = np.linspace(0, 2 * math.pi, 200)
        ax2.plot(60 * np.cos(th), 60 * np.sin(th), "k-", lw=0.6)
        ax2.plot(20 * np.cos(th), 20 * np.sin(th), "k:", lw=0.6)
        ax2.set_aspect("equal"); ax2.set_xlabel("x (mm)")
        if k == 0:
            ax2.set_ylabel("z (mm), up")
        ax2.set_title(f"Fig. 7: cross-section, t = {t:.2f} s", fontsize=9)
    fig.colorbar(sc, ax=fig.axes, shrink=0.6, label="C_m (DEM steps in the zone)")
    fig.suptitle("RFB 10 G, 1.8 u_mf, reduced slice: particles coloured by C_m; spray cone in red" +
                 (" (quick)" if quick else ""))
    fig.savefig(os.path.join(out, "fig06_07.png"), dpi=110)
    plt.close(fig)


def draw_fb(folder, out, quick):
    snaps = snapshots(folder)
    vmax = max(float(np.percentile(cm, 99)) for _, _, cm in snaps) or 1.0
    fig, axes = plt.subplots(1, 4, figsize=(14, 4.5))
    for ax, (t, pos, cm) in zip(axes, snaps):
        sc = ax.scatter(pos[:, 0] * 1e3, pos[:, 2] * 1e3, c=cm, s=3, cmap="viridis", vmin=0, vmax=vmax)
        ax.set_aspect("equal"); ax.set_xlim(-60, 60); ax.set_ylim(0, 120)
        ax.set_xlabel("x (mm)"); ax.set_title(f"t = {t:.2f} s", fontsize=9)
    axes[0].set_ylabel("z (mm)")
    fig.colorbar(sc, ax=list(axes), shrink=0.8, label="C_m")
    fig.suptitle("Fig. 12: FB 1 G, 1.8 u_mf, reduced slice, front view coloured by C_m" + (" (quick)" if quick else ""))
    fig.savefig(os.path.join(out, "fig12.png"), dpi=110)
    plt.close(fig)


def main():
    p = pr.parser(__doc__, end=False)
    a = p.parse_args()
    rfb = pr.rfb("rfb-G10-1.8umf", 10, 1.8, pr.RFB_END, a.quick)
    fb = pr.fb(a.quick)
    out = pr.out_dir(a.quick)
    draw_rfb(rfb, out, a.quick)
    draw_fb(fb, out, a.quick)
    share_rfb, t_rfb = bubble_share(rfb, True)
    items = [pr.item(f"bubbles in the RFB bed region r > 48 mm (cells with eps > {BUBBLE}) at t = {t_rfb} s",
                     f"{100 * share_rfb:.1f} %", share_rfb > 0, paper="bubbles visible (Fig. 7)")]
    rows = [["rfb", t_rfb, share_rfb]]
    sys.exit(pr.write_result("fig06_07_12", items, rows, ["bed", "time", "bubble_cell_share"], a.quick, sys.argv,
                             {"RFB": rfb, "FB": fb}))


if __name__ == "__main__":
    main()
