#!/usr/bin/python3
"""Plots and summary of a coupled FB run folder (cases/common/run_fb_coupled.sh).

Reads  run_info.txt, mesh.json, postProcessing/pressureDrop.dat, postProcessing/coating.csv,
       the ascii voidage fields of the write times, VTK-particles/particles_*.txt,
       log.cfdDemFoam (progress lines)
Writes pressure_drop.png  bed pressure drop (inlet - outlet) against the fully fluidized value
       coating_cv.png     Cv(t) (paper eq. 19, Fig. 13) and the never-coated fraction
       bubbling.png       voidage statistics of the bed region and the bed surface over time
       voidage_maps.png   voidage in the x-z plane (mid-depth cell row) at a few write times
       particles.png      particle positions (x-z, a slab about mid-depth) at a few dump times
       summary.txt, summary.json

Fully fluidized pressure drop: the bed's weight per area, N m_p g / (W D); the solver's p has
no hydrostatic part of the gas, so the buoyancy (rho_f / rho_p = 0.09 %) is not subtracted
from the measured drop; both values are reported.
Bubbling: the bed region is the cells below the settled bed height H_bed (the expanded bed
always covers it); a cell is a bubble cell when its voidage exceeds 0.8 (the paper's
Ergun / Wen-Yu switch). Reported per write time: mean and standard deviation of the voidage
there and the fraction of bubble cells; from the particle dumps, the bed surface (99th
percentile of the centre heights).

  plot_fb.py RUN
"""
import argparse
import csv
import json
import os
import re

import numpy as np

from rfbcoating import params as paper_params
from rfbcoating.results import save_figure
from rfbcoating.liggghts import read_dump

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BUBBLE = 0.8


def read_info(path):
    info = {}
    for line in open(path):
        if "=" in line:
            k, v = line.rstrip("\n").split("=", 1)
            info[k.strip()] = v.strip()
    return info


def read_field(path, ncells):
    """internalField of an ascii volScalarField as an array of ncells."""
    text = open(path).read()
    i = text.index("internalField")
    rest = text[i + len("internalField"):].lstrip()
    if rest.startswith("uniform"):
        return np.full(ncells, float(rest.split()[1].rstrip(";")))
    m = re.match(r"nonuniform\s+List<scalar>\s*(\d+)\s*\(", rest)
    if not m:
        raise RuntimeError("%s: cannot parse internalField" % path)
    n = int(m.group(1))
    body = rest[m.end():rest.index(")", m.end())]
    values = np.array(body.split(), dtype=float)
    if n != ncells or len(values) != ncells:
        raise RuntimeError("%s: %d values, mesh has %d cells" % (path, len(values), ncells))
    return values


def dump_step(path):
    with open(path) as f:
        f.readline()
        return int(f.readline())


def solver_cost(run):
    """(wall s, DEM %, CFD %, coupling %, pieces) of cfdDemFoam over the whole run, or None without a
    progress line. A run continued from a checkpoint keeps the earlier pieces' logs as
    log.cfdDemFoam.until-<T> (rfbcoating.checkpoint), and each piece's wall clock starts at 0: the
    wall time is the sum of each piece's last progress line, the shares weighted by the pieces'
    wall times."""
    def end_time(name):  # the T of log.cfdDemFoam.until-<T>, None for any other file
        try:
            return float(name.rsplit("until-", 1)[1]) if name.startswith("log.cfdDemFoam.until-") else None
        except ValueError:
            return None
    earlier = sorted((f for f in os.listdir(run) if end_time(f) is not None), key=end_time)
    pieces = []
    for path in [os.path.join(run, f) for f in earlier] + [os.path.join(run, "log.cfdDemFoam")]:
        prog = [l for l in open(path, errors="replace") if l.startswith("progress:")] if os.path.exists(path) else []
        m = re.search(r"wall ([0-9.eE+-]+) s.*DEM ([0-9.eE+-]+) %, CFD ([0-9.eE+-]+) %, coupling ([0-9.eE+-]+) %",
                      prog[-1]) if prog else None
        if m:
            pieces.append([float(g) for g in m.groups()])
    if not pieces:
        return None
    wall = sum(p[0] for p in pieces)
    shares = [sum(p[0] * p[k] for p in pieces) / max(wall, 1e-12) for k in (1, 2, 3)]
    return (wall, *shares, len(pieces))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    a = ap.parse_args()
    run = a.run
    par = paper_params.read()
    info = read_info(os.path.join(run, "run_info.txt"))
    mesh = json.load(open(os.path.join(run, "mesh.json")))
    N, depth, W = int(info["N"]), float(info["depth"]), 2.0 * par["R"]
    u0, umf, Hbed = float(info["u0"]), float(info["umf"]), float(info["bed_height"])
    # the DEM's clock starts at the settle's end; coating time counts from the spray start
    t0 = float(info.get("settle", 0.0)) + float(info.get("coat_start", 0.0))
    dt = float(info.get("dt", par["dt"]))
    area = W * depth
    weight = N * par["mp"] * par["g0"] / area
    buoyant = weight * (1.0 - 1.205 / par["rho"])
    S = {"variant": info["variant"], "N": N, "depth_m": depth, "u0_m_s": u0, "umf_m_s": umf,
         "u0_over_umf": float(info["multiple"]), "settled_bed_height_m": Hbed,
         "fully_fluidized_dp_Pa": weight, "fully_fluidized_dp_buoyancy_Pa": buoyant}
    lines = ["FB %s: %d particles, depth %.4g m, u0 %.4f m/s = %s u_mf (u_mf %.4f m/s, Wen & Yu, 1 G)"
             % (info["variant"], N, depth, u0, info["multiple"], umf),
             "settled bed height %.2f mm" % (Hbed * 1e3)]

    # ---- pressure drop
    rows = [l.split() for l in open(os.path.join(run, "postProcessing", "pressureDrop.dat")) if not l.startswith("#")]
    t = np.array([float(r[0]) for r in rows])
    dp = np.array([float(r[1]) for r in rows])
    late = t >= 0.5 * t[-1]
    # running mean over 0.01 s: the raw drop jumps from step to step (a particle changing cell
    # changes d(eps)/dt, and the incompressible gas answers at once)
    nav = max(1, int(round(0.01 / max(float(np.median(np.diff(t))), 1e-12)))) if len(t) > 1 else 1
    smooth = np.full(len(dp), np.nan)
    if len(dp) >= nav:
        smooth[nav // 2:nav // 2 + len(dp) - nav + 1] = np.convolve(dp, np.ones(nav) / nav, mode="valid")
    S["dp_std_second_half_0.01s_mean_Pa"] = float(np.nanstd(smooth[late]))
    S.update({"dp_mean_second_half_Pa": float(dp[late].mean()), "dp_std_second_half_Pa": float(dp[late].std()),
              "dp_ratio": float(dp[late].mean() / weight)})
    lines.append("pressure drop, second half (t >= %.3g s): mean %.1f Pa, std %.1f Pa (of its 0.01 s running mean %.1f Pa); "
                 "fully fluidized N m g / A = %.1f Pa (%.1f Pa less buoyancy); ratio %.3f"
                 % (0.5 * t[-1], dp[late].mean(), dp[late].std(), np.nanstd(smooth[late]), weight, buoyant, dp[late].mean() / weight))
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t, dp, lw=0.3, color="0.7", label="cfdDemFoam, inlet - outlet, every CFD step")
    ax.plot(t, smooth, lw=1.0, color="C0", label="running mean over 0.01 s")
    ax.axhline(weight, color="k", ls="--", label="fully fluidized N m g / A = %.0f Pa" % weight)
    ax.set_xlabel("t (s, coupled)")
    ax.set_ylabel("pressure drop (Pa)")
    ax.set_ylim(0, max(2.0 * weight, float(np.percentile(dp, 99.5)) * 1.1))
    ax.set_title("FB %s, u0 = %s u_mf" % (info["variant"], info["multiple"]), fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, os.path.join(run, "pressure_drop.png"), dpi=120)
    plt.close(fig)

    # ---- coating
    coating = os.path.join(run, "postProcessing", "coating.csv")
    if os.path.exists(coating):
        data = [r for r in csv.DictReader(open(coating)) if float(r["time"]) >= t0 - 1e-9]
        if not data:
            lines.append("coating: the spray opens at t = %s s of the coupled run, after this run's end"
                         % info.get("coat_start", "0"))
        if data:
            tc = np.array([float(r["time"]) for r in data]) - t0
            cv = np.array([float(r["Cv"]) for r in data])
            unc = np.array([float(r["uncoatedFraction"]) for r in data])
            fig, ax = plt.subplots(figsize=(7, 4))
            ax.plot(tc, cv, "b-", label="Cv (eq. 19)")
            ax.set_xlabel("coating time (s)")
            ax.set_ylabel("Cv of C_m", color="b")
            settled = cv[tc >= 0.1 * tc[-1]]
            ax.set_ylim(0, 1.3 * float(settled.max()) if settled.size else None)
            ax2 = ax.twinx()
            ax2.plot(tc, unc, "r--", label="never coated")
            ax2.set_ylabel("fraction never coated", color="r")
            ax2.set_ylim(0, 1)
            ax.set_title("FB %s, u0 = %s u_mf: Cv of the coating mass (cf. paper Fig. 13)" % (info["variant"], info["multiple"]), fontsize=10)
            fig.tight_layout()
            save_figure(fig, os.path.join(run, "coating_cv.png"), dpi=120)
            plt.close(fig)
            last = data[-1]
            # time spent outside the zone per entry: (N T - total residence) / entries; unlike the
            # fix's mean circulation time (exits followed by an entry within the run) it counts the
            # particles still away at the end and the first wait, so it is not cut off by T
            outside = (N * tc[-1] - float(last["meanCoating"]) * N * dt) / max(float(last["entries"]), 1.0)
            S["outside_time_per_entry_s"] = outside
            S.update({"coating_time_s": float(tc[-1]), "final_Cv": float(last["Cv"]),
                      "final_mean_Cm": float(last["meanCoating"]),
                      "never_coated": float(last["uncoatedFraction"]),
                      "mean_circulation_time_s": float(last["meanCirculationTime"]),
                      "zone_entries": int(float(last["entries"]))})
            lines += ["coating after %.3f s: Cv %.4g, mean C_m %.4g DEM steps, never coated %.4f, "
                      "mean circulation time %.4g s (%d entries; paper FB 2.43 s, RFB 10 G 0.68 s)"
                      % (tc[-1], float(last["Cv"]), float(last["meanCoating"]), float(last["uncoatedFraction"]),
                         float(last["meanCirculationTime"]), int(float(last["entries"]))),
                      "time outside the zone per entry (N T - residence) / entries: %.3f s (not cut off by the run length)"
                      % outside]

    # ---- voidage of the bed region at the write times
    nx, ny, nz = mesh["nx"], mesh["ny"], mesh["nz"]
    nc = nx * ny * nz
    zc = mesh["z"][0] + (np.arange(nz) + 0.5) * (mesh["z"][1] - mesh["z"][0]) / nz
    kz = np.repeat(np.arange(nz), nx * ny)  # x fastest, then y, then z (one block)
    bed = (zc[kz] > 0.0) & (zc[kz] < Hbed)  # above the plate (a plenum lies below z = 0)
    times = []
    for name in os.listdir(run):
        try:
            tv = float(name)
        except ValueError:
            continue
        if tv > 0 and os.path.exists(os.path.join(run, name, "voidage")):
            times.append((tv, name))
    times.sort()
    vt, vmean, vstd, vbub, maps = [], [], [], [], []
    for tv, name in times:
        eps = read_field(os.path.join(run, name, "voidage"), nc)
        vt.append(tv)
        vmean.append(float(eps[bed].mean()))
        vstd.append(float(eps[bed].std()))
        vbub.append(float((eps[bed] > BUBBLE).mean()))
        maps.append(eps.reshape(nz, ny, nx)[:, ny // 2, :])
    # particle dumps: bed surface and snapshots
    dumpDir = os.path.join(run, "VTK-particles")
    dumps = sorted((f for f in os.listdir(dumpDir) if re.match(r"particles_\d+\.txt$", f)),
                   key=lambda f: int(re.findall(r"\d+", f)[0])) if os.path.isdir(dumpDir) else []
    dt_, surf, zmean = [], [], []
    step0 = None
    snaps = []
    for f in dumps:
        b = read_dump(os.path.join(dumpDir, f))
        step = dump_step(os.path.join(dumpDir, f))
        step0 = step if step0 is None else step0
        dt_.append((step - step0) * dt)
        surf.append(float(np.percentile(b["z"], 99)))
        zmean.append(float(b["z"].mean()))
        snaps.append((dt_[-1], b))
    if vt:
        # t = 0 of the coupled run: the settled bed, for reference
        S.update({"bed_region_cells": int(bed.sum()), "voidage_bed_mean": float(np.mean(vmean)),
                  "voidage_bed_std_mean": float(np.mean(vstd)), "bubble_cell_fraction_mean": float(np.mean(vbub)),
                  "bubble_cell_fraction_max": float(np.max(vbub))})
        lines.append("bed region (z < %.1f mm, %d cells) over %d write times: voidage mean %.3f, spread (std) %.3f "
                     "(min %.3f, max %.3f), bubble cells (eps > %.1f) %.1f %% (max %.1f %%)"
                     % (Hbed * 1e3, bed.sum(), len(vt), np.mean(vmean), np.mean(vstd), np.min(vstd), np.max(vstd),
                        BUBBLE, 100 * np.mean(vbub), 100 * np.max(vbub)))
    if surf:
        s = np.array(surf[1:]) if len(surf) > 1 else np.array(surf)
        S.update({"bed_surface_mean_m": float(s.mean()), "bed_surface_std_m": float(s.std()),
                  "bed_surface_initial_m": surf[0]})
        lines.append("bed surface (99th percentile of centre heights) %.1f mm initially, then mean %.1f mm, std %.1f mm "
                     "over %d dumps" % (surf[0] * 1e3, s.mean() * 1e3, s.std() * 1e3, len(s)))
    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    if vt:
        ax[0].plot(vt, vstd, "b.-", label="std of voidage, z < H_bed")
        ax[0].plot(vt, vbub, "r.-", label="fraction of cells with eps > %.1f" % BUBBLE)
        ax[0].plot(vt, vmean, "k.-", label="mean voidage, z < H_bed")
        ax[0].legend(fontsize=8)
        ax[0].set_ylim(0, 1)
    ax[0].set_title("FB %s: bubbling (voidage of the bed region)" % info["variant"], fontsize=10)
    if surf:
        ax[1].plot(dt_, np.array(surf) * 1e3, "g.-", label="bed surface (99 % of centres below)")
        ax[1].plot(dt_, np.array(zmean) * 1e3, "m.-", label="mean centre height")
        ax[1].axhline(Hbed * 1e3, color="k", ls="--", label="settled bed height")
        ax[1].legend(fontsize=8)
    ax[1].set_xlabel("t (s, coupled)")
    ax[1].set_ylabel("height (mm)")
    fig.tight_layout()
    save_figure(fig, os.path.join(run, "bubbling.png"), dpi=120)
    plt.close(fig)

    extent = [mesh["x"][0] * 1e3, mesh["x"][1] * 1e3, mesh["z"][0] * 1e3, mesh["z"][1] * 1e3]
    zshow = min(mesh["z"][1], max(4.0 * Hbed, 0.1)) * 1e3
    if maps:
        pick = sorted(set(np.linspace(0, len(maps) - 1, min(6, len(maps))).round().astype(int)))
        fig, axs = plt.subplots(1, len(pick), figsize=(2.3 * len(pick) + 1, 4.2), squeeze=False)
        for j, k in enumerate(pick):
            im = axs[0, j].imshow(maps[k], origin="lower", extent=extent, vmin=0.35, vmax=1.0, cmap="viridis",
                                  aspect="equal")
            axs[0, j].set_ylim(extent[2], zshow)
            axs[0, j].set_title("t = %.3f s" % vt[k], fontsize=9)
            axs[0, j].set_xlabel("x (mm)")
        axs[0, 0].set_ylabel("z (mm)")
        fig.colorbar(im, ax=axs.ravel().tolist(), label="voidage", shrink=0.8)
        fig.suptitle("FB %s: voidage, mid-depth cell row" % info["variant"], fontsize=10)
        save_figure(fig, os.path.join(run, "voidage_maps.png"), dpi=110)
        plt.close(fig)
    if snaps:
        pick = sorted(set(np.linspace(0, len(snaps) - 1, min(6, len(snaps))).round().astype(int)))
        slab = 0.5 * min(depth, 0.006)
        fig, axs = plt.subplots(1, len(pick), figsize=(2.3 * len(pick) + 1, 4.2), squeeze=False)
        cmax = max(float(np.percentile(snaps[-1][1].get("f_spray[1]", np.zeros(1)), 95)), 1.0)
        for j, k in enumerate(pick):
            tk, b = snaps[k]
            sel = np.abs(b["y"]) < slab
            col = b.get("f_spray[1]", np.zeros_like(b["x"]))[sel]
            axs[0, j].scatter(b["x"][sel] * 1e3, b["z"][sel] * 1e3, s=1.5, c=col, cmap="plasma", vmin=0, vmax=cmax)
            axs[0, j].set_xlim(extent[0], extent[1])
            axs[0, j].set_ylim(0, zshow)
            axs[0, j].set_aspect("equal")
            axs[0, j].set_title("t = %.3f s" % tk, fontsize=9)
            axs[0, j].set_xlabel("x (mm)")
        axs[0, 0].set_ylabel("z (mm)")
        fig.suptitle("FB %s: particles with |y| < %.0f mm, colour C_m" % (info["variant"], slab * 1e3), fontsize=10)
        save_figure(fig, os.path.join(run, "particles.png"), dpi=110)
        plt.close(fig)

    # ---- cost: every piece of the run (solver_cost)
    cost = solver_cost(run)
    if cost:
        wall, dem, cfd, cpl, n = cost
        S.update({"wall_solver_s": wall, "dem_percent": dem, "cfd_percent": cfd, "coupling_percent": cpl,
                  "solver_pieces": n})
        lines.append("cost: cfdDemFoam %.1f s for %.3f s simulated (%.0f s per simulated s%s); DEM %.1f %%, CFD %.1f %%, "
                     "coupling %.1f %%" % (wall, t[-1], wall / max(t[-1], 1e-12),
                                          ", %d pieces" % n if n > 1 else "", dem, cfd, cpl))
    log = os.path.join(run, "log.cfdDemFoam")
    prog = [l for l in open(log, errors="replace") if l.startswith("progress:")] if os.path.exists(log) else []
    if prog:
        m = re.search(r"outside mesh (\d+)", prog[-1])
        if m:
            S["outside_mesh_last"] = int(m.group(1))
    if "wall_coupled_s" in info:
        S["wall_coupled_s"] = float(info["wall_coupled_s"])
    open(os.path.join(run, "summary.txt"), "w").write("\n".join(lines) + "\n")
    json.dump(S, open(os.path.join(run, "summary.json"), "w"), indent=1)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
