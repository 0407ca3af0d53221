#!/usr/bin/python3
"""The divided voidage on a periodic slice: a particle's parts beyond the cyclic front or back go to
the cells on the other side, as LIGGGHTS has the particle's image there.

A slice of the RFB annulus (6 mm deep, cyclic front and back, 12 graded radial cells, 30 sectors,
2 axial cells) holds frozen particles (d 2 mm) whose centres lie 0.2-0.3 mm inside the front or the
back face, and some in the middle. cfdDemFoam (voidageMethod divided) runs two gas steps; then
every cell's solid volume (1 - eps) V (V from OpenFOAM's writeCellVolumes) must equal the 24 parts
deposited here, each at its centroid taken modulo the depth, to 1e-6 of a part; the total must be
the particles' volume and the solver's progress line must say `solid outside the mesh 0`.
Before the grid wrapped the axial coordinate the parts beyond a face fell outside the mesh (counted,
so the volume balance held), and the spun-up slice lost 6.0 % of its solid volume to the gas
(docs/verification-coupling.md#the-divided-voidage-lost-the-parts-beyond-a-periodic-face).

  tests/tools/periodic_slice_voidage.py --solver build/bin/cfdDemFoam [--blockmesh /usr/bin/blockMesh]
      [--postprocess /usr/bin/postProcess] [--keep DIR]"""
import argparse
import math
import os
import re
import sys

import numpy as np

from rfbcoating.bed import divided_part_offsets
from rfbcoating.openfoam import read_field
from rfbcoating.testing import make_annulus_case, run_logged as run, work_folder

FILTER, R, DEPTH, NR, GRADING, NTHETA, NZ = 0.02, 0.06, 0.006, 12, 0.5, 30, 2
D = 0.002
DT = 1e-4


def radial_faces():
    q = GRADING ** (1 / (NR - 1))
    widths = q ** np.arange(NR)
    return FILTER + np.concatenate([[0], np.cumsum(widths / widths.sum() * (R - FILTER))])


def cell_index(points):
    """(radial, sector, axial) index of each point (x, y, z); the vessel axis is y, theta from +x
    right-handed about +y (rfb_mesh.py: z = -r sin theta); y is taken modulo the depth."""
    x, y, z = points[:, 0], points[:, 1], points[:, 2]
    i = np.searchsorted(radial_faces(), np.hypot(x, z), side="right") - 1
    theta = np.mod(np.arctan2(-z, x), 2 * math.pi)
    j = np.minimum((theta / (2 * math.pi) * NTHETA).astype(int), NTHETA - 1)
    wrapped = np.mod(y + 0.5 * DEPTH, DEPTH) - 0.5 * DEPTH
    k = np.minimum(((wrapped + 0.5 * DEPTH) / DEPTH * NZ).astype(int), NZ - 1)
    return list(zip(i.tolist(), j.tolist(), k.tolist()))


def particles():
    """Centres 0.2-0.3 mm inside the back (+y) and the front (-y) face and in the middle, at radii
    in the bed, apart in angle (no overlaps)."""
    centres = []
    for n in range(24):
        theta = 2 * math.pi * (n + 0.3) / 24
        r = 0.045 + 0.012 * (n % 4) / 3
        y = (0.5 * DEPTH - 0.0002, -0.5 * DEPTH + 0.0003, 0.0011)[n % 3]
        centres.append((r * math.cos(theta), y, -r * math.sin(theta)))
    return np.array(centres)


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--solver", required=True)
    p.add_argument("--blockmesh", default="/usr/bin/blockMesh")
    p.add_argument("--postprocess", default="/usr/bin/postProcess")
    p.add_argument("--project-dir", default="/usr/share/openfoam")
    p.add_argument("--keep", metavar="DIR", help="run in DIR and keep it")
    a = p.parse_args()
    env = dict(os.environ, WM_PROJECT_DIR=a.project_dir)
    centres = particles()
    properties = ("model A;\nviscous true;\ndragModel ErgunWenYu;\nvoidageMethod divided;\nminVoidage 0;\n"
                  "grid { type cylindrical; origin (0 0 0); axis (0 1 0); reference (1 0 0); }\n"
                  "distributor { patch inlet; superficialVelocity 0.1; axis (0 1 0); swirl none; rampTime 0; }\n"
                  'particles frozen;\nfrozenCoeffs { file "$FOAM_CASE/constant/particles.dat"; }\n'
                  "progress { interval 1e-4; pressureDropFrom inlet; pressureDropTo outlet; }\n")
    with work_folder(a.keep, "periodic-slice-voidage-") as work:
        case = os.path.join(work, "case")
        end = 2 * DT
        make_annulus_case(case, properties, [f"{x!r} {y!r} {z!r} {D!r}" for x, y, z in centres], end, DT,
                          ["--filter", str(FILTER), "--depth", str(DEPTH), "--nr", str(NR), "--grading",
                           str(GRADING), "--ntheta", str(NTHETA), "--nz", str(NZ), "--periodic"], a.blockmesh, env)
        log = run([os.path.abspath(a.solver), "-case", case], env, os.path.join(case, "log.cfdDemFoam"))
        run([a.postprocess, "-case", case, "-func", "writeCellVolumes", "-time", repr(end)], env,
            os.path.join(case, "log.writeCellVolumes"))
        run([a.postprocess, "-case", case, "-func", "writeCellCentres", "-time", repr(end)], env,
            os.path.join(case, "log.writeCellCentres"))
        failures = check(case, end, log, centres)
    if failures:
        sys.exit("periodic_slice_voidage: " + "; ".join(failures))
    print("periodic_slice_voidage: every cell's solid volume is the wrapped parts' (24 particles at the cyclic "
          "faces and in the middle), none outside the mesh")


def check(case, end, log, centres):
    folder = os.path.join(case, repr(end))
    V = np.array(read_field(os.path.join(folder, "V")))
    C = np.array(read_field(os.path.join(folder, "C")))
    eps = np.array(read_field(os.path.join(folder, "voidage")))
    solid = (1 - eps) * V
    part = math.pi / 6 * D ** 3 / 24
    expected = {}
    for centre in centres:
        for cell in cell_index(centre + 0.5 * D * divided_part_offsets()):
            expected[cell] = expected.get(cell, 0.0) + part
    failures = []
    cells = cell_index(C)
    if len(set(cells)) != len(cells):
        return [f"the mesh's {len(cells)} cell centres do not map to distinct (r, theta, y) cells here"]
    wrong = [(cell, s, expected.get(cell, 0.0)) for cell, s in zip(cells, solid)
             if abs(s - expected.get(cell, 0.0)) > 1e-6 * part]
    if wrong:
        cell, got, want = wrong[0]
        failures.append(f"{len(wrong)} cells hold other solid volumes than the wrapped parts, e.g. cell "
                        f"(radial, sector, axial) {cell}: {got / part:.4f} parts, expected {want / part:.4f}")
    total = solid.sum() / (len(centres) * 24 * part)
    if abs(total - 1) > 1e-6:
        failures.append(f"the cells hold {total:.6f} of the particles' volume")
    outside = [float(v) for v in re.findall(r"solid outside the mesh ([-+0-9.eE]+)", log)]
    if not outside:
        failures.append("the progress lines do not report 'solid outside the mesh'")
    elif max(outside) != 0.0:
        failures.append(f"solid outside the mesh {max(outside):g} (expected 0)")
    return failures


if __name__ == "__main__":
    main()
