#!/usr/bin/python3
"""--vessel-wall of the coupled RFB driver (rotating frame): `mesh` puts the lab frame's 240-gon
STL, held at rest, in place of the primitive cylinder. Checked on a short run (3 ms) from a bed
spun up for 0.1 s in a temporary folder: the DEM log has a mesh wall/gran fix with cylMesh (its
own: the default filter is a primitive, fix wall/gran/turning) and no primitive vessel wall, the default
defines the primitive and no cylMesh, and both runs keep every particle inside the gas mesh.
(What the wall changes in a bed: docs/verification-coupling.md, 2 s runs.)"""
import os
import re
import sys
import tempfile

from rfbcoating.testing import run_logged, spun_up_bed

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def main():
    failures = []
    with tempfile.TemporaryDirectory() as work:
        bed = spun_up_bed(work)
        for wall in ("primitive", "mesh"):
            case = os.path.join(work, wall)
            run_logged([os.path.join(ROOT, "cases", "rfb-reduced", "Allrun"), "--umf", "annulus", "--end", "0.003",
                        "--vessel-wall", wall, "--restart", os.path.join(bed, "bed_spunup.restart"), "--run-dir", case],
                       None, os.path.join(work, f"log.{wall}"))
            log = open(os.path.join(case, "log.liggghts"), errors="replace").read()
            # the commands LIGGGHTS ran (the if branches it took), not the comments or the if lines
            ran = [l for l in log.splitlines() if l.startswith("fix ")]
            mesh_wall = [l for l in ran if "wall/gran" in l and re.search(r"n_meshes 1 meshes cylMesh\b", l)]
            primitive = [l for l in ran if re.match(r"fix cylinder all wall/gran .*primitive type 2 ycylinder", l)]
            if wall == "mesh" and not (mesh_wall and not primitive):
                failures.append("--vessel-wall mesh: the DEM log should have a wall/gran fix with 'n_meshes 1 meshes "
                                f"cylMesh' and no primitive vessel wall (mesh wall lines {len(mesh_wall)}, primitive {len(primitive)})")
            if wall == "primitive" and not (primitive and not any("cylMesh" in l for l in ran)):
                failures.append("--vessel-wall primitive (default): the DEM log should define the primitive vessel wall "
                                "and no cylMesh")
            lost = re.findall(r"particles 3529 \(outside mesh (\d+)\)", open(os.path.join(work, f"log.{wall}")).read())
            if not lost or any(int(n) for n in lost):
                failures.append(f"--vessel-wall {wall}: the progress lines should report 3529 particles, none outside "
                                f"the mesh (found {lost[-3:] if lost else 'no progress line'})")
    for f in failures:
        print("FAIL " + f)
    if not failures:
        print("PASS --vessel-wall mesh and primitive: the DEM walls they ask for, every particle kept")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
