#!/usr/bin/python3
"""Ordered initial arrangement of the conventional fluidized bed (FB; paper Fig. 12, initial
condition) as a LIGGGHTS data file.

The box of the paper's vessel: width W = 2 R (x, from paper_dem.in) and depth D (y), the
distributor at z = 0, the gas outlet (and a DEM lid) at z = --height. N particles on a simple
cubic lattice of spacing a = --spacing * d, filled layer by layer from the bottom; the last
(top) layer takes the remainder, spread evenly over its sites. Wall clearance c everywhere.

Full box: layers in y between the front and back covers (y = +-D/2).
Periodic slice (--periodic): the box is periodic in y with length D, the y layers spaced
D / n so that the lattice is periodic too (as cases/rfb-dem/make_initial_bed.py).

Velocities: a random velocity (normal, --jitter m/s per component, fixed --seed), so that the
lattice does not fall as a rigid block. Writes atom_style granular data (id type diameter
density x y z; velocities id vx vy vz wx wy wz) and a JSON sidecar.
"""
import argparse
import json
import math
import os

import numpy as np

from rfbcoating import params as paper_params
from rfbcoating.lattice import add_lattice_arguments, layers_y, min_distance


def main():
    p = paper_params.read()
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_lattice_arguments(ap, p)
    ap.add_argument("--height", type=float, default=0.25, help="box height (gas outlet, DEM lid), m")
    a = ap.parse_args()

    d, rho, W = p["d"], p["rho"], 2.0 * p["R"]
    if a.spacing <= 1.0:
        raise SystemExit("--spacing must be > 1 (no overlaps)")
    N = a.n if a.n is not None else int(round(p["N0"] * a.depth / p["depth0"]))
    if N < 1:
        raise SystemExit("--n must be >= 1")
    s = a.spacing * d
    c = a.clearance * d
    span_x = W - d - 2.0 * c
    nx = int(math.floor(span_x / s + 1e-12)) + 1
    xs = (np.arange(nx) - 0.5 * (nx - 1)) * s
    ys = layers_y(a.depth, d, s, c, a.periodic)
    per_layer = nx * len(ys)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    layer = np.column_stack([X.ravel(), Y.ravel()])
    out, remaining, k = [], N, 0
    while remaining > 0:
        z = 0.5 * d + c + k * s
        if remaining >= per_layer:
            sites = layer
        else:  # the top layer: the remainder spread evenly over its sites
            sites = layer[np.floor(np.arange(remaining) * per_layer / remaining).astype(int)]
        out.append(np.column_stack([sites, np.full(len(sites), z)]))
        remaining -= len(sites)
        k += 1
    xyz = np.vstack(out)
    assert len(xyz) == N, (len(xyz), N)
    top = float(xyz[:, 2].max())
    if top > a.height - 0.5 * d - c:
        raise SystemExit("the box of height %.4g m cannot hold %d particles at spacing %.4g m (top %.4g m)"
                         % (a.height, N, s, top))
    if np.abs(xyz[:, 0]).max() > 0.5 * W - 0.5 * d:
        raise SystemExit("a particle overlaps a side wall")
    if not a.periodic and np.abs(xyz[:, 1]).max() > 0.5 * a.depth - 0.5 * d:
        raise SystemExit("a particle overlaps a cover")
    dmin = min_distance(xyz, s * 1.05, a.depth if a.periodic else None)
    if dmin <= d:
        raise SystemExit("particles overlap: closest centres %.6g m <= d" % dmin)

    m = a.margin
    ylo, yhi = (-0.5 * a.depth, 0.5 * a.depth) if a.periodic else (-0.5 * a.depth - m, 0.5 * a.depth + m)
    rng = np.random.default_rng(a.seed)
    v = rng.normal(0.0, a.jitter, size=(N, 3))
    with open(a.out, "w") as f:
        f.write("LIGGGHTS data file: FB ordered arrangement, %d particles, width %.6g m, depth %.6g m, "
                "height %.6g m, %s\n\n" % (N, W, a.depth, a.height, "periodic slice" if a.periodic else "full box"))
        f.write("%d atoms\n3 atom types\n\n" % N)
        f.write("%.10g %.10g xlo xhi\n%.10g %.10g ylo yhi\n%.10g %.10g zlo zhi\n\n"
                % (-0.5 * W - m, 0.5 * W + m, ylo, yhi, -m, a.height + m))
        f.write("Atoms\n\n")
        for i, (x, y, z) in enumerate(xyz, start=1):
            f.write("%d 1 %.10g %.10g %.12g %.12g %.12g\n" % (i, d, rho, x, y, z))
        f.write("\nVelocities\n\n")
        for i, u in enumerate(v, start=1):
            f.write("%d %.12g %.12g %.12g 0 0 0\n" % (i, u[0], u[1], u[2]))
    meta = {"N": N, "width": W, "depth": a.depth, "height": a.height, "periodic": bool(a.periodic),
            "nx": nx, "ny": len(ys), "layers": k, "spacing": s, "top_initial": top,
            "closest_centres": float(dmin), "jitter": a.jitter, "seed": a.seed}
    with open(os.path.splitext(a.out)[0] + ".json", "w") as f:
        json.dump(meta, f, indent=1)
    print("make_initial_bed: %d particles, %d x %d sites per layer, %d layers, top centre %.4f m, "
          "closest centres %.4g m -> %s" % (N, nx, len(ys), k, top, dmin, a.out))


if __name__ == "__main__":
    main()
