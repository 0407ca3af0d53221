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

  validation/packed_annulus_ergun.py --solver build/bin/cfdDemFoam [--voidage-method divided] [--smoothing L]
      [--nr 12] [--grading 0.5] [--u0 1.0] [--dt 1e-4] [--dump cases/rfb-dem/run/reduced-rotating/bed_spunup.dump]"""
import argparse
import math
import os
import shutil
import sys
import tempfile

from rfbcoating.bed import analyse_bed
from rfbcoating.liggghts import read_dump
from rfbcoating.testing import make_annulus_case, run_logged as run

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
R, RHO, MU = 0.06, 1.205, 1.8e-5


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--solver", required=True)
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
    a = p.parse_args()
    env = dict(os.environ, WM_PROJECT_DIR=a.project_dir)
    if not os.path.exists(a.dump):
        sys.exit(f"{a.dump} not found: run cases/rfb-dem/Allrun first (the spun-up reduced bed)")
    bed = read_dump(a.dump)
    particles = [f"{x!r} {y!r} {z!r} {2 * r!r}" for x, y, z, r in zip(bed["x"], bed["y"], bed["z"], bed["radius"])]
    shape = analyse_bed(a.dump, a.depth, R, 0.001)
    r_i, e, d = shape["r_in"], 1 - shape["plateau"], 2 * float(bed["radius"][0])
    work = a.keep or tempfile.mkdtemp()
    try:
        case = os.path.join(work, "case")
        if not a.dt > 0:
            sys.exit(f"packed_annulus_ergun.py: --dt must be > 0, got {a.dt}")
        make_annulus_case(case, properties(a), particles, max(0.03, 300 * a.dt), a.dt,
                          ["--filter", str(a.filter), "--depth", str(a.depth), "--nr", str(a.nr), "--grading",
                           str(a.grading), "--periodic", "--nz", "1"], a.blockmesh, env)
        run([os.path.abspath(a.solver), "-case", case], env, os.path.join(case, "log.cfdDemFoam"))
        report(case, a, r_i, e, d, len(particles))
    finally:
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)


def properties(a):
    """couplingProperties: frozen particles, lab frame, u0 radially inward."""
    return (f"model A;\nviscous true;\ndragModel ErgunWenYu;\nvoidageMethod {a.voidage_method};\nminVoidage 0;\n"
            f"voidageSmoothingLength {a.smoothing!r};\n"
            "grid { type cylindrical; origin (0 0 0); axis (0 1 0); reference (1 0 0); }\n"
            f"distributor {{ patch inlet; superficialVelocity {a.u0}; axis (0 1 0); swirl none; rampTime 0; }}\n"
            'particles frozen;\nfrozenCoeffs { file "$FOAM_CASE/constant/particles.dat"; }\n'
            "progress { interval 0.01; pressureDropFrom inlet; pressureDropTo outlet; }\n")


def report(case, a, r_i, e, d, count):
    rows = [l.split() for l in open(os.path.join(case, "postProcessing", "pressureDrop.dat")) if not l.startswith("#")]
    total = float(rows[-1][1])
    freeboard = 0.5 * RHO * a.u0 ** 2 * R ** 2 * (1 / a.filter ** 2 - 1 / r_i ** 2)
    ergun = (150 * MU * (1 - e) ** 2 / (e ** 3 * d ** 2) * a.u0 * R * math.log(R / r_i)
             + 1.75 * RHO * (1 - e) / (e ** 3 * d) * a.u0 ** 2 * R ** 2 * (1 / r_i - 1 / R))
    ratio = (total - freeboard) / ergun
    print(f"{count} frozen particles, r_i {r_i:.5f} m, eps {e:.4f}, voidage {a.voidage_method} smoothed over "
          f"{a.smoothing} m, {a.nr} cells "
          f"radially (grading {a.grading}), u0 {a.u0} m/s, dt {a.dt:g} s: bed drop {total - freeboard:.2f} Pa (inlet - outlet "
          f"{total:.2f}, freeboard {freeboard:.2f}), Ergun over the annulus {ergun:.2f} Pa, ratio {ratio:.4f}")
    if a.tolerance is not None and abs(ratio - 1) > a.tolerance:
        sys.exit(f"packed annulus off Ergun by {100 * (ratio - 1):+.1f} % (tolerance {100 * a.tolerance:g} %)")


if __name__ == "__main__":
    main()
