#!/usr/bin/python3
"""Paper Figs. 6, 7 and 12 are pictures: the bed in 3D (Fig. 6) and in a cross-section (Fig. 7)
with the particles coloured by their coating mass C_m at several coating times, and the FB's
front view (Fig. 12). Rendered headless with Debian's VTK (ParaView's, python3-paraview; under xvfb-run when
there is no display: the script re-runs itself so) from the run's VTK outputs: the particle dumps
VTK-particles/particles_<step>.vtk (spheres of their radius, coloured by C_m) over the gas
voidage of the nearest written time (VTK/, foamToVTK; grey, the bubbles light: eps > 0.8 is the
paper's Ergun / Wen-Yu switch), cut at mid-depth (rfbcoating.render). The RFB is drawn in the
lab: the rotating-frame coordinates are turned back by the frame angle, so that the spray cone
(apex on the axis, pointing up, red) stays at the top as in the paper. The same view opens in
ParaView from cases/common/paraview/bed_state.py (File > Load State, or pvbatch).
Asserted: bubbles are there (cells with eps > 0.8 in the settled bed region at the last time).
Uses the runs of fig10_cv_G.py (RFB 10 G) and fig13_fb_against_rfb.py (FB), made when missing.

  validation/paper/fig06_07_12_pictures.py [--quick]     (needs: apt-get install python3-paraview xvfb)"""
import math
import os
import re
import shutil
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import paper_runs as pr  # noqa: E402
from rfbcoating import render  # noqa: E402
from rfbcoating.openfoam import read_field  # noqa: E402

BUBBLE = 0.8


def snapshots(folder, count=4):
    """(coating time, particle VTK dump, frame angle in degrees, gas .vtm of the nearest written
    time) at `count` dumps spread over the coating time."""
    dt = pr.case_value(folder, "demTimeStep")
    start = pr.case_value(folder, "coatStart", 0.0)
    omega = pr.case_value(folder, "vesselOmega", 0.0)
    rotating = pr.case_value(folder, "labFrame", 1.0) == 0.0
    dumps = sorted((int(f.split("_")[1].split(".")[0]), f) for f in os.listdir(os.path.join(folder, "VTK-particles"))
                   if re.fullmatch(r"particles_[0-9]+\.vtk", f))
    if not dumps:
        sys.exit(f"fig06_07_12: {folder}/VTK-particles: no particles_<step>.vtk dumps")
    coated = [(s, f) for s, f in dumps if (s - dumps[0][0]) * dt > start]
    if len(coated) < count:
        sys.exit(f"fig06_07_12: {folder}: {len(coated)} particle dumps after the spray start, {count} needed")
    picks = [coated[int(k * (len(coated) - 1) / (count - 1))] for k in range(count)]
    gas = render.gas_times(os.path.join(folder, "VTK"))
    out = []
    for step, name in picks:
        t = (step - dumps[0][0]) * dt
        # fix rotating/frame turns at omega about +y from the spin-up's start (the DEM clock's
        # zero): a frame point is in the lab at R_y(theta) x, theta = omega (clockOrigin + t)
        angle = math.degrees(omega * (pr.case_value(folder, "clockOrigin", 0.0) + t)) if rotating else 0.0
        vtm = min(gas, key=lambda g: abs(g[0] - t))[1]
        out.append((t - start, os.path.join(folder, "VTK-particles", name), angle, vtm))
    return out


def panels(folder, views, out, tag, title, cone, circles, size, **camera):
    """Render each snapshot in each view into out/<tag>_<k>_<view>.png; returns [(t, [png per view])]
    with C_m coloured on one scale (the 99th percentile of the last snapshot)."""
    snaps = snapshots(folder)
    last = render.read_particles(snaps[-1][1])
    from vtkmodules.util.numpy_support import vtk_to_numpy
    cm_max = float(np.percentile(vtk_to_numpy(last.GetPointData().GetArray("f_spray[1]")), 99)) or 1.0
    result = []
    for k, (t, dump, angle, vtm) in enumerate(snaps):
        particles = render.read_particles(dump)
        gas = render.read_gas(vtm)
        pngs = []
        for view in views:
            png = os.path.join(out, f"{tag}_{k}_{view}.png")
            render.render(png, particles, cm_max, gas=gas if view == "front" else None, angle_deg=angle, view=view,
                          title=f"{title}, t = {t:.2f} s", cone=cone, circles=circles, size=size, **camera)
            pngs.append(png)
        result.append((t, pngs))
    return result, cm_max


def compose(result, rows, path, suptitle, cm_max):
    """One PNG of the rendered panels: a column per time, a row per view."""
    fig, axes = plt.subplots(rows, len(result), figsize=(3.6 * len(result), 3.4 * rows), squeeze=False)
    for j, (t, pngs) in enumerate(result):
        for i, png in enumerate(pngs):
            axes[i][j].imshow(plt.imread(png))
            axes[i][j].set_axis_off()
    fig.suptitle(f"{suptitle} (C_m from 0 to {cm_max:.0f} DEM steps in the zone, viridis)")
    fig.tight_layout()
    pr.save_figure(fig, path, dpi=110)
    plt.close(fig)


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
    h, half = pr.case_value(folder, "coneHeight"), math.radians(pr.case_value(folder, "halfAngle"))
    work = os.path.join(out, "render")
    os.makedirs(work, exist_ok=True)
    result, cm_max = panels(folder, ("oblique", "front"), work, "rfb", "RFB 10 G", (h, half),
                            (0.06, pr.case_value(folder, "filterRadius")), (700, 700))
    compose(result, 2, os.path.join(out, "fig06_07.png"),
            "Figs. 6 (top, 3D) and 7 (bottom, cross-section over the gas voidage): RFB 10 G, 1.8 u_mf, reduced slice"
            + (" (quick)" if quick else ""), cm_max)


def draw_fb(folder, out, quick):
    work = os.path.join(out, "render")
    os.makedirs(work, exist_ok=True)
    result, cm_max = panels(folder, ("front",), work, "fb", "FB 1 G", None, (), (700, 700), focus=(0, 0, 0.06),
                            half_height=0.066)
    compose(result, 1, os.path.join(out, "fig12.png"),
            "Fig. 12: FB 1 G, 1.8 u_mf, reduced slice, front view over the gas voidage" + (" (quick)" if quick else ""), cm_max)


def main():
    p = pr.parser(__doc__, end=False)
    a = p.parse_args()
    try:
        render.in_virtual_display(sys.argv)
        render.require_vtk()
    except render.RendererMissing as e:
        print(f"fig06_07_12: skipped: {e}")
        sys.exit(77)  # a package this machine lacks: ctest reports a skip, not a failure
    except render.RenderError as e:
        sys.exit(f"fig06_07_12: {e}")
    rfb = pr.rfb("rfb-G10-1.8umf", 10, 1.8, pr.RFB_END, a.quick)
    fb = pr.fb(a.quick)
    out = pr.out_dir(a.quick)
    try:
        draw_rfb(rfb, out, a.quick)
        draw_fb(fb, out, a.quick)
    except render.RenderError as e:
        sys.exit(f"fig06_07_12: {e}")
    shutil.rmtree(os.path.join(out, "render"), ignore_errors=True)  # the panels are in the figures
    share_rfb, t_rfb = bubble_share(rfb, True)
    items = [pr.item(f"bubbles in the RFB bed region r > 48 mm (cells with eps > {BUBBLE}) at t = {t_rfb} s",
                     f"{100 * share_rfb:.1f} %", share_rfb > 0, paper="bubbles visible (Fig. 7)")]
    rows = [["rfb", t_rfb, share_rfb]]
    sys.exit(pr.write_result("fig06_07_12", items, rows, ["bed", "time", "bubble_cell_share"], a.quick, sys.argv,
                             {"RFB": rfb, "FB": fb}))


if __name__ == "__main__":
    main()
