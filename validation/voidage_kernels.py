#!/usr/bin/python3
"""The voidage kernels against the exact cell voidage of a spun-up bed, on the cases' radial grid.

The particles of a LIGGGHTS dump of the spun-up reduced bed (cases/rfb-dem) are deposited on the
radial cells of the RFB annulus (the filter to R; averaged over the angle and the slice's depth, so
a cell here is a ring of the grid's cells) three ways:
  exact    each sphere split over the rings by 8000 sample points that fill it evenly
           (rfbcoating.bed.sphere_samples(20)): the cell-averaged solid fraction to 0.1 %;
  centre   the paper's: the whole sphere in the ring of its centre;
  divided  the 24 parts of coupling/Voidage.cpp (3 equal-volume shells x 8 octants) in the rings of
           their centroids.
For each kernel: the RMS and largest difference of the ring voidage from the exact one, and the
pressure drop of Ergun's law summed over the rings in series at u0 = 1 m/s (the superficial
velocity u0 R / r integrated over each ring at its voidage), against Ergun over the annulus at the
bed's bulk voidage (validation/packed_annulus_ergun.py's reference). This 1-D sum is not the
solver's drop (the solver's cells also vary in angle, and the flow finds the looser ones); it says
what each kernel's voidage alone does to Ergun's steep (1-e)^2/e^3, and what the exact voidage
of a layered bed gives.

  validation/voidage_kernels.py [--dump cases/rfb-dem/run/reduced-rotating/bed_spunup.dump]
      [--grids 12:0.5,24:1,48:1] [--check] [--quick] [--out validation/results/voidage_kernels.json]

--check: divided nearer the exact voidage than centre (RMS) on the cases' grid (12 cells, grading
0.5), and every kernel keeping the bed's solid volume in the rings to 1e-9 (round-off of 8000 equal shares); exit 1 when one fails.
--quick (ctest, label validation): --check on a bed spun up 0.1 s in a temporary folder."""
import argparse
import datetime
import json
import math
import os
import sys

import numpy as np

from rfbcoating import runs
from rfbcoating.bed import analyse_bed, divided_part_offsets, sphere_samples
from rfbcoating.liggghts import read_dump
from rfbcoating.testing import spun_up_bed, work_folder

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
R, FILTER, DEPTH, RHO, MU, U0 = 0.06, 0.02, 0.006, 1.205, 1.8e-5, 1.0


KERNELS = {"exact": lambda: np.array(sphere_samples(20)), "centre": lambda: np.zeros((1, 3)),
           "divided": divided_part_offsets}


def radial_faces(cells, grading):
    """blockMesh's simpleGrading: widths in geometric progression, last / first = grading."""
    q = grading ** (1.0 / (cells - 1)) if cells > 1 else 1.0
    widths = q ** np.arange(cells)
    faces = FILTER + np.concatenate([[0.0], np.cumsum(widths / widths.sum() * (R - FILTER))])
    faces[-1] = R
    return faces


def ring_solid(bed, faces, offsets):
    """Solid volume per ring: each sphere's volume in equal shares at its centre + radius x offset."""
    x, z, radius = bed["x"], bed["z"], bed["radius"]
    volume = 4.0 / 3.0 * math.pi * radius ** 3
    solid = np.zeros(len(faces) - 1)
    for start in range(0, len(x), 1000):
        sl = slice(start, start + 1000)
        r = np.hypot(x[sl, None] + radius[sl, None] * offsets[None, :, 0],
                     z[sl, None] + radius[sl, None] * offsets[None, :, 2]).ravel()
        weights = np.repeat(volume[sl] / len(offsets), len(offsets))
        ring = np.searchsorted(faces, r, side="right") - 1
        inside = (ring >= 0) & (ring < len(solid))
        solid += np.bincount(ring[inside], weights=weights[inside], minlength=len(solid))
    return solid


def ergun_series(eps, faces, d):
    """Ergun summed over the rings in series at the superficial u0 R / r (Pa); a ring at eps <= 0
    (more solid than room: the kernel's failure on cells smaller than the particles) gives inf."""
    if (eps <= 0).any():
        return math.inf
    r1, r2 = faces[:-1], faces[1:]
    return float((150 * MU * (1 - eps) ** 2 / (eps ** 3 * d ** 2) * U0 * R * np.log(r2 / r1)
                  + 1.75 * RHO * (1 - eps) / (eps ** 3 * d) * U0 ** 2 * R ** 2 * (1 / r1 - 1 / r2)).sum())


def study(dump, grids):
    bed = read_dump(dump)
    d = 2.0 * float(bed["radius"][0])
    shape = analyse_bed(dump, DEPTH, R, 0.001)
    r_i, bulk = shape["r_in"], 1.0 - shape["plateau"]
    reference = (150 * MU * (1 - bulk) ** 2 / (bulk ** 3 * d ** 2) * U0 * R * math.log(R / r_i)
                 + 1.75 * RHO * (1 - bulk) / (bulk ** 3 * d) * U0 ** 2 * R ** 2 * (1 / r_i - 1 / R))
    total = float((4.0 / 3.0 * math.pi * bed["radius"] ** 3).sum())
    rows = []
    for cells, grading in grids:
        faces = radial_faces(cells, grading)
        rings = math.pi * (faces[1:] ** 2 - faces[:-1] ** 2) * DEPTH
        eps = {name: 1.0 - ring_solid(bed, faces, make()) / rings for name, make in KERNELS.items()}
        for name, e in eps.items():
            diff = e - eps["exact"]
            kept = float(((1.0 - e) * rings).sum()) / total
            dp = ergun_series(e, faces, d)
            rows.append({"cells": cells, "grading": grading, "kernel": name, "rms_from_exact": float(np.sqrt(np.mean(diff ** 2))),
                         "largest_from_exact": float(np.abs(diff).max()), "solid_kept": kept,
                         "ergun_series_pa": dp, "ergun_series_over_bulk": dp / reference,
                         "wall_ring_voidage": float(e[-1]), "voidage": [float(v) for v in e]})
    return {"r_in": r_i, "bulk_voidage": bulk, "ergun_bulk_pa": reference, "particles": int(len(bed["x"])), "rows": rows}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--dump", default=os.path.join(ROOT, "cases", "rfb-dem", "run", "reduced-rotating", "bed_spunup.dump"))
    p.add_argument("--grids", default="12:0.5,24:1,48:1", help="radial cells:grading, comma-separated")
    p.add_argument("--check", action="store_true")
    p.add_argument("--quick", action="store_true", help="--check on a bed spun up 0.1 s here")
    p.add_argument("--out", help="write the result as JSON here (default: validation/results/voidage_kernels.json "
                   "unless --check)")
    a = p.parse_args()
    if a.quick:
        with work_folder(None, "voidage-kernels-") as work:
            a.dump, a.check = os.path.join(spun_up_bed(work), "bed_spunup.dump"), True
            return run(a)
    return run(a)


def run(a):
    if not os.path.exists(a.dump):
        sys.exit(f"voidage_kernels.py: {a.dump} not found: run cases/rfb-dem/Allrun first (the spun-up reduced bed)")
    try:
        grids = [(int(g.split(":")[0]), float(g.split(":")[1])) for g in a.grids.split(",")]
    except (ValueError, IndexError):
        sys.exit(f"voidage_kernels.py: --grids {a.grids!r}: expected cells:grading,... (e.g. 12:0.5,24:1)")
    if any(c < 1 or not g > 0 for c, g in grids):
        sys.exit(f"voidage_kernels.py: --grids {a.grids!r}: cells must be >= 1 and grading > 0")
    result = study(a.dump, grids)
    print(f"{result['particles']} particles, r_i {1e3 * result['r_in']:.2f} mm, bulk voidage {result['bulk_voidage']:.4f}, "
          f"Ergun over the annulus at it {result['ergun_bulk_pa']:.1f} Pa (u0 {U0} m/s)")
    print("cells grading kernel   RMS from exact  largest  wall ring eps  series Ergun / bulk")
    for row in result["rows"]:
        print(f"{row['cells']:5d} {row['grading']:7g} {row['kernel']:8s} {row['rms_from_exact']:14.4f} "
              f"{row['largest_from_exact']:8.4f} {row['wall_ring_voidage']:14.4f} {row['ergun_series_over_bulk']:20.3f}")
    out = a.out or (None if a.check else os.path.join(ROOT, "validation", "results", "voidage_kernels.json"))
    if out:
        result.update({"command": " ".join(["validation/voidage_kernels.py"] + sys.argv[1:]), "commit": runs.git_commit(),
                       "date": datetime.date.today().isoformat(), "dump": os.path.relpath(a.dump, ROOT)})
        os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
        with open(out + ".tmp", "w") as f:
            json.dump(result, f, indent=1)
        os.replace(out + ".tmp", out)
        print(f"voidage_kernels.py: wrote {out}")
    if a.check:
        failures = [f"{row['kernel']} on {row['cells']} cells keeps {row['solid_kept']:.12f} of the solid"
                    for row in result["rows"] if abs(row["solid_kept"] - 1) > 1e-9]
        cases = {row["kernel"]: row for row in result["rows"] if (row["cells"], row["grading"]) == (12, 0.5)}
        if len(cases) == 3 and not cases["divided"]["rms_from_exact"] < cases["centre"]["rms_from_exact"]:
            failures.append(f"divided ({cases['divided']['rms_from_exact']:.4f}) not nearer the exact voidage than centre "
                            f"({cases['centre']['rms_from_exact']:.4f}) on the cases' grid")
        if len(cases) < 3:
            failures.append("--check needs the cases' grid 12:0.5 in --grids")
        if failures:
            sys.exit("voidage_kernels.py: " + "; ".join(failures))
        print("voidage_kernels.py: check passed")


if __name__ == "__main__":
    main()
