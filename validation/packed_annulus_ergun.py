#!/usr/bin/python3
"""Frozen packed annulus (a spun-up RFB bed) against Ergun integrated over the annulus.

The particles of a LIGGGHTS dump of the spun-up bed (cases/rfb-dem) are frozen in the RFB
annulus mesh of the coupled case; gas enters at r = R at u0 (below u_mf) radially inward. The
inlet - outlet pressure drop minus the freeboard's Bernoulli part is compared with
    dP = 150 mu (1-e)^2/(e^3 d^2) u0 R ln(R/r_i) + 1.75 rho (1-e)/(e^3 d) u0^2 R^2 (1/r_i - 1/R),
r_i and e from the dump (rfbcoating.bed.analyse_bed: e is the bulk voidage,
the median of the interior 1 mm bins). Without --tolerance a study: it asserts nothing (exit 0
whatever the ratio); with --tolerance it exits 1 when the ratio is off 1 by more. The ratio depends on the radial cell size against d and on the voidage method, since
the bed's voidage is not uniform (looser at the distributor wall and at the free surface,
whose cell is partly empty) and Ergun's (1-e)^2/e^3 is steep (validation/README.md).

  validation/packed_annulus_ergun.py [--solver build/bin/cfdDemFoam] [--voidage-method divided] [--smoothing L]
      [--nr 12] [--grading 0.5] [--u0 1.0] [--dt 1e-4] [--dump cases/rfb-dem/run/reduced-rotating/bed_spunup.dump]
  validation/packed_annulus_ergun.py --study [--out validation/results/packed_annulus]
  validation/packed_annulus_ergun.py --quick

--study: every voidage method (centre, divided) on the radial grids 12 cells graded 0.5 (the
cases'), 24 and 48 uniform, each unsmoothed and smoothed over 1, 2 and 4 mm (24 runs, about 5
min); a run the solver stops (more solid than room in a cell) is recorded as such. Writes
study.csv, study.json (with the command, commit and date) and study.png into --out.
--quick (ctest, label validation): on a bed spun up 0.1 s in a temporary folder, centre and
divided on the cases' grid unsmoothed and smoothed over 2 mm; fails unless every run ends with a
finite drop and smoothing lowers the ratio for both methods (the convexity of Ergun's
(1-e)^2/e^3 over a bed spread into its freeboard, validation/README.md)."""
import argparse
import csv
import datetime
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

from rfbcoating import runs
from rfbcoating.results import save_figure
from rfbcoating.bed import analyse_bed
from rfbcoating.liggghts import read_dump
from rfbcoating.testing import make_annulus_case, spun_up_bed, work_folder

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
R, RHO, MU = 0.06, 1.205, 1.8e-5


STUDY_METHODS = ("centre", "divided")
STUDY_GRIDS = ((12, 0.5), (24, 1.0), (48, 1.0))
STUDY_SMOOTHING = (0.0, 0.001, 0.002, 0.004)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--solver", help="cfdDemFoam (default: the build's, rfbcoating.runs.build_bin())")
    p.add_argument("--blockmesh", default="/usr/bin/blockMesh")
    p.add_argument("--project-dir", default="/usr/share/openfoam")
    p.add_argument("--dump", default=os.path.join(ROOT, "cases", "rfb-dem", "run", "reduced-rotating", "bed_spunup.dump"))
    p.add_argument("--depth", type=float, default=0.006)
    p.add_argument("--filter", type=float, default=0.02)
    p.add_argument("--u0", type=float, default=1.0)
    p.add_argument("--voidage-method", default="centre")
    p.add_argument("--smoothing", type=float, default=0.0, help="voidageSmoothingLength, m (0: none)")
    p.add_argument("--nr", type=int, default=12)
    p.add_argument("--grading", type=float, default=0.5)
    p.add_argument("--dt", type=float, default=1e-4, help="gas time step, s (the run lasts 300 of them, at least 0.03 s)")
    p.add_argument("--tolerance", type=float, default=None, help="exit 1 when the ratio is off 1 by more")
    p.add_argument("--keep", metavar="DIR", help="run in DIR and keep it")
    p.add_argument("--study", action="store_true", help="the voidage method x grid x smoothing study")
    p.add_argument("--quick", action="store_true", help="the study's check on a bed spun up 0.1 s here")
    p.add_argument("--out", default=os.path.join(ROOT, "validation", "results", "packed_annulus"),
                   help="--study: the folder of its results")
    a = p.parse_args()
    a.solver = a.solver or os.path.join(runs.build_bin(), "cfdDemFoam")
    if not a.dt > 0:
        sys.exit(f"packed_annulus_ergun.py: --dt must be > 0, got {a.dt}")
    if a.quick:
        with work_folder(a.keep, "packed-annulus-") as work:
            a.dump = os.path.join(spun_up_bed(work), "bed_spunup.dump")
            return quick(a)
    if not os.path.exists(a.dump):
        sys.exit(f"packed_annulus_ergun.py: {a.dump} not found: run cases/rfb-dem/Allrun first (the spun-up reduced bed)")
    if a.study:
        return study(a)
    point = run_point(a, a.voidage_method, a.nr, a.grading, a.smoothing)
    if point["stopped"]:
        sys.exit(f"packed_annulus_ergun.py: cfdDemFoam stopped: {point['stopped']}")
    print(point["line"])
    if a.tolerance is not None and abs(point["ratio"] - 1) > a.tolerance:
        sys.exit(f"packed annulus off Ergun by {100 * (point['ratio'] - 1):+.1f} % (tolerance {100 * a.tolerance:g} %)")


def run_point(a, method, cells, grading, smoothing):
    """One frozen-bed run: a dict with the ratio of the bed drop to Ergun, or `stopped` (the
    solver's last error line) when cfdDemFoam stops."""
    env = dict(os.environ, WM_PROJECT_DIR=a.project_dir)
    bed = read_dump(a.dump)
    particles = [f"{x!r} {y!r} {z!r} {2 * r!r}" for x, y, z, r in zip(bed["x"], bed["y"], bed["z"], bed["radius"])]
    shape = analyse_bed(a.dump, a.depth, R, 0.001)
    r_i, e, d = shape["r_in"], 1 - shape["plateau"], 2 * float(bed["radius"][0])
    point = {"voidage": method, "cells": cells, "grading": grading, "smoothing_m": smoothing, "u0": a.u0, "dt": a.dt,
             "r_in": r_i, "bulk_voidage": e, "particles": len(particles), "stopped": None}
    work = a.keep or tempfile.mkdtemp()
    try:
        case = os.path.join(work, "case")
        make_annulus_case(case, properties(method, smoothing, a.u0), particles, max(0.03, 300 * a.dt), a.dt,
                          ["--filter", str(a.filter), "--depth", str(a.depth), "--nr", str(cells), "--grading",
                           str(grading), "--periodic", "--nz", "1"], a.blockmesh, env)
        try:
            result = subprocess.run([os.path.abspath(a.solver), "-case", case], env=env, capture_output=True, text=True,
                                    errors="replace", timeout=1800)
        except subprocess.TimeoutExpired:
            point["stopped"] = "no end after 1800 s (a run of 300 gas steps takes about 10 s)"
            return point
        with open(os.path.join(case, "log.cfdDemFoam"), "w") as f:
            f.write(result.stdout + result.stderr)
        if result.returncode != 0:
            point["stopped"] = fatal_error(result.stdout + result.stderr)
            return point
        point.update(measure(case, a, r_i, e, d, len(particles), method, cells, grading, smoothing))
        return point
    finally:
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)


def fatal_error(output):
    """The message of OpenFOAM's FATAL ERROR block (the first line after its heading), else the
    output's last line."""
    lines = [l.strip() for l in output.splitlines() if l.strip()]
    for i, line in enumerate(lines[:-1]):
        if "FATAL ERROR" in line:
            return lines[i + 1][:300]
    return (lines or ["no output"])[-1][:300]


def study(a):
    points = []
    for method in STUDY_METHODS:
        for cells, grading in STUDY_GRIDS:
            for smoothing in STUDY_SMOOTHING:
                point = run_point(a, method, cells, grading, smoothing)
                print(point["line"] if not point["stopped"] else
                      f"{method}, {cells} cells (grading {grading:g}), smoothed over {smoothing:g} m: stopped: {point['stopped']}",
                      flush=True)
                points.append(point)
    os.makedirs(a.out, exist_ok=True)
    columns = ["voidage", "cells", "grading", "smoothing_m", "ratio", "bed_drop_pa", "ergun_pa", "stopped"]
    write_atomically(os.path.join(a.out, "study.csv"), lambda f: (
        csv.writer(f).writerow(columns),
        csv.writer(f).writerows([[p.get(c) if p.get(c) is not None else "" for c in columns] for p in points])))
    stamp = {"command": " ".join(["validation/packed_annulus_ergun.py"] + sys.argv[1:]), "commit": runs.git_commit(),
             "date": datetime.date.today().isoformat(), "dump": os.path.relpath(a.dump, ROOT), "u0": a.u0, "dt": a.dt,
             "points": [{k: v for k, v in p.items() if k != "line"} for p in points]}
    write_atomically(os.path.join(a.out, "study.json"), lambda f: json.dump(stamp, f, indent=1))
    plot(points, os.path.join(a.out, "study.png"))
    print(f"packed_annulus_ergun.py: wrote {a.out}/study.{{csv,json,png}}")


def quick(a):
    failures = []
    ratios = {}
    for method in STUDY_METHODS:
        for smoothing in (0.0, 0.002):
            point = run_point(a, method, 12, 0.5, smoothing)
            if point["stopped"] or not math.isfinite(point.get("ratio", math.nan)):
                failures.append(f"{method} smoothed over {smoothing} m: {point['stopped'] or 'no finite drop'}")
                continue
            print(point["line"])
            ratios[method, smoothing] = point["ratio"]
    for method in STUDY_METHODS:
        if (method, 0.0) in ratios and (method, 0.002) in ratios and not ratios[method, 0.002] < ratios[method, 0.0]:
            failures.append(f"{method}: smoothing over 2 mm did not lower the ratio ({ratios[method, 0.0]:.4f} -> "
                            f"{ratios[method, 0.002]:.4f})")
    if failures:
        sys.exit("packed_annulus_ergun.py --quick: " + "; ".join(failures))
    print("packed_annulus_ergun.py --quick: check passed")


def write_atomically(path, write):
    with open(path + ".tmp", "w", newline="") as f:
        write(f)
    os.replace(path + ".tmp", path)


def plot(points, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(STUDY_METHODS), figsize=(10, 4), sharey=True)
    for ax, method in zip(axes, STUDY_METHODS):
        for cells, grading in STUDY_GRIDS:
            rows = [p for p in points if p["voidage"] == method and p["cells"] == cells and p["grading"] == grading]
            done = [p for p in rows if not p["stopped"]]
            line, = ax.plot([1e3 * p["smoothing_m"] for p in done], [p["ratio"] for p in done], "o-",
                            label=f"{cells} cells" + (f", grading {grading:g}" if grading != 1 else ""))
            for p in rows:
                if p["stopped"]:
                    ax.plot([1e3 * p["smoothing_m"]], [1.0], "x", color=line.get_color(), ms=9)
                    ax.annotate(f"{cells} cells: the run stops", (1e3 * p["smoothing_m"], 1.0), xytext=(8, -3),
                                textcoords="offset points", fontsize=8, color=line.get_color())
        ax.axhspan(0.95, 1.05, color="0.9", zorder=0, label="Ergun +- 5 %")
        ax.set_title(f"voidage {method}")
        ax.set_xlabel("smoothing length (mm)")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("bed drop / Ergun at the bulk voidage")
    axes[0].legend(fontsize=8)
    fig.suptitle("Frozen packed annulus (the spun-up reduced bed, u0 = 1 m/s) against Ergun")
    fig.tight_layout()
    save_figure(fig, path, dpi=110)


def properties(method, smoothing, u0):
    """couplingProperties: frozen particles, lab frame, u0 radially inward."""
    return (f"model A;\nviscous true;\ndragModel ErgunWenYu;\nvoidageMethod {method};\nminVoidage 0;\n"
            f"voidageSmoothingLength {smoothing!r};\n"
            "grid { type cylindrical; origin (0 0 0); axis (0 1 0); reference (1 0 0); }\n"
            f"distributor {{ patch inlet; superficialVelocity {u0}; axis (0 1 0); swirl none; rampTime 0; }}\n"
            'particles frozen;\nfrozenCoeffs { file "$FOAM_CASE/constant/particles.dat"; }\n'
            "progress { interval 0.01; pressureDropFrom inlet; pressureDropTo outlet; }\n")


def measure(case, a, r_i, e, d, count, method, cells, grading, smoothing):
    rows = [l.split() for l in open(os.path.join(case, "postProcessing", "pressureDrop.dat")) if not l.startswith("#")]
    total = float(rows[-1][1])
    freeboard = 0.5 * RHO * a.u0 ** 2 * R ** 2 * (1 / a.filter ** 2 - 1 / r_i ** 2)
    ergun = (150 * MU * (1 - e) ** 2 / (e ** 3 * d ** 2) * a.u0 * R * math.log(R / r_i)
             + 1.75 * RHO * (1 - e) / (e ** 3 * d) * a.u0 ** 2 * R ** 2 * (1 / r_i - 1 / R))
    ratio = (total - freeboard) / ergun
    line = (f"{count} frozen particles, r_i {r_i:.5f} m, eps {e:.4f}, voidage {method} smoothed over "
            f"{smoothing} m, {cells} cells radially (grading {grading}), u0 {a.u0} m/s, dt {a.dt:g} s: bed drop "
            f"{total - freeboard:.2f} Pa (inlet - outlet {total:.2f}, freeboard {freeboard:.2f}), Ergun over the annulus "
            f"{ergun:.2f} Pa, ratio {ratio:.4f}")
    return {"ratio": ratio, "bed_drop_pa": total - freeboard, "ergun_pa": ergun, "line": line}


if __name__ == "__main__":
    main()
