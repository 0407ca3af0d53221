#!/usr/bin/python3
"""Impact speeds of a LIGGGHTS run of the FB slice: the normal approach speed of particle pairs
about to touch (centre distance within [d, 1.05 d], closing), from the text dumps
(VTK-particles/particles_*.txt: id x y z vx vy vz ...) between --from and --to (s on the DEM
clock), the slice periodic in y. Prints the percentiles: the reference speed of the Hertz
parameters (contact_params.py --v-ref) is chosen from them (README.md, "Contact law")."""
import argparse
import glob
import os
import re

import numpy as np
from scipy.spatial import cKDTree

from rfbcoating.openfoam import coupling_value
from rfbcoating.runs import dem_clock

DT, D = 1.5e-5, 0.002


def read_dump(path):
    with open(path) as f:
        lines = f.readlines()
    head = lines[8].split()[2:]
    data = np.loadtxt(lines[9:])
    return {h: data[:, k] for k, h in enumerate(head)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run", help="run folder of cases/fb-paper (with VTK-particles/)")
    ap.add_argument("--from", dest="t0", type=float, default=1.3)
    ap.add_argument("--to", dest="t1", type=float, default=1e9)
    ap.add_argument("--depth", type=float, default=0.006, help="periodic depth in y, m (default 0.006)")
    ap.add_argument("--every", type=int, default=10, help="use every N-th dump (default 10)")
    a = ap.parse_args()
    files = sorted((p for p in glob.glob(os.path.join(a.run, "VTK-particles", "particles_*.txt")) if re.search(r"_(\d+)\.txt$", p)),
                   key=lambda p: int(re.findall(r"_(\d+)\.txt$", p)[0]))
    # LIGGGHTS' clock at a dump's step (not step x DT when the run's DEM step is not its bed's)
    dem_time = dem_clock(a.run, coupling_value(a.run, "demTimeStep") or DT)
    files = [p for p in files if a.t0 <= dem_time(int(re.findall(r"_(\d+)\.txt$", p)[0])) <= a.t1][::a.every]
    speeds, pspeed = [], []
    for p in files:
        b = read_dump(p)
        pos = np.column_stack([b["x"] + 1.0, (b["y"] + a.depth / 2) % a.depth, b["z"] + 1.0])
        vel = np.column_stack([b["vx"], b["vy"], b["vz"]])
        tree = cKDTree(pos, boxsize=[10.0, a.depth, 10.0])
        pairs = tree.query_pairs(1.05 * D, output_type="ndarray")
        dx = pos[pairs[:, 0]] - pos[pairs[:, 1]]
        dx[:, 1] -= a.depth * np.round(dx[:, 1] / a.depth)
        r = np.linalg.norm(dx, axis=1)
        keep = r >= D
        n = dx[keep] / r[keep, None]
        vn = np.einsum("ij,ij->i", vel[pairs[keep, 0]] - vel[pairs[keep, 1]], n)
        speeds.append(-vn[vn < 0])
        pspeed.append(np.linalg.norm(vel, axis=1))
    s, ps = np.concatenate(speeds), np.concatenate(pspeed)
    print("%d dumps from %g s: %d closing pairs; approach speed (m/s) median %.3f, 90 %% %.3f, 99 %% %.3f, max %.3f; "
          "particle speed median %.3f, 99 %% %.3f" % (len(files), a.t0, s.size, np.median(s), np.percentile(s, 90),
                                                       np.percentile(s, 99), s.max(), np.median(ps), np.percentile(ps, 99)))


if __name__ == "__main__":
    main()
