#!/usr/bin/python3
"""Ordered initial arrangement of the RFB bed (paper Fig. 2a) as a LIGGGHTS data file.

Exactly N particles on concentric rings about the vessel axis (y), filled from the wall
inward: ring k at radius r_k = R - d/2 - c - k a with floor(2 pi r_k / a) sites, the same
rings repeated in layers along y. The last (innermost) ring takes the remainder, spread
evenly in angle. Centre spacing a = spacing * d (default 1.1 d) in every direction, wall
clearance c, so nothing overlaps a wall or another particle (checked here).

Full vessel: layers between the front and back covers (y = +-depth/2).
Periodic slice (--periodic): the box is periodic in y with length depth, layers spaced
depth / n_layers so that the lattice is also periodic.

Velocities: a random velocity (normal, --jitter m/s per component, fixed --seed) relative to
the vessel, so that the lattice's layers do not stay planar; with --corotate G (lab frame) the
vessel's rigid rotation omega x r and spin omega are added, omega from G and paper_dem.in.

Writes atom_style granular data (columns: id type diameter density x y z; velocities:
id vx vy vz wx wy wz) and a JSON sidecar.
"""
import argparse
import json
import math
import os

import numpy as np

from rfbcoating import params as paper_params
from rfbcoating.lattice import add_lattice_arguments, layers_y, min_distance


def ring_sites(N, R, d, a, clearance, ys):
    """Positions (N x 3) filled ring by ring from the wall inward."""
    nl = len(ys)
    out = []
    remaining = N
    k = 0
    r_out = R - 0.5 * d - clearance
    while remaining > 0:
        r = r_out - k * a
        if r < a:
            raise SystemExit("the vessel cannot hold %d particles at spacing %.4g m" % (N, a))
        n_ring = int(math.floor(2.0 * math.pi * r / a))
        # chord between neighbours must stay above the spacing factor's intent (> d)
        theta = 2.0 * math.pi * np.arange(n_ring) / n_ring + (0.5 * (2 * math.pi / n_ring) if k % 2 else 0.0)
        if remaining >= n_ring * nl:
            for y in ys:
                out.append(np.column_stack([r * np.cos(theta), np.full(n_ring, y), r * np.sin(theta)]))
            remaining -= n_ring * nl
        else:
            q, extra = divmod(remaining, nl)
            for j, y in enumerate(ys):
                m = q + (1 if j < extra else 0)
                if m == 0:
                    continue
                idx = np.floor(np.arange(m) * n_ring / m).astype(int)
                t = theta[idx]
                out.append(np.column_stack([r * np.cos(t), np.full(m, y), r * np.sin(t)]))
            remaining = 0
        k += 1
    return np.vstack(out), r_out - (k - 1) * a


def main():
    p = paper_params.read()
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_lattice_arguments(ap, p)
    ap.add_argument("--corotate", type=float, default=0.0, metavar="G",
                    help="lab frame: start co-rotating with the vessel at G (v = omega x r, spin omega); "
                         "default 0: at rest in the data's coordinates (the rotating frame)")
    args = ap.parse_args()

    R, d, rho = p["R"], p["d"], p["rho"]
    if args.spacing <= 1.0:
        raise SystemExit("--spacing must be > 1 (no overlaps)")
    N = args.n if args.n is not None else int(round(p["N0"] * args.depth / p["depth0"]))
    if N < 1:
        raise SystemExit("--n must be >= 1")
    a = args.spacing * d
    c = args.clearance * d
    ys = layers_y(args.depth, d, a, c, args.periodic)
    xyz, r_inner = ring_sites(N, R, d, a, c, ys)
    assert len(xyz) == N, (len(xyz), N)

    # checks: inside the cylinder and between the covers with clearance; no overlaps
    r = np.hypot(xyz[:, 0], xyz[:, 2])
    if r.max() > R - 0.5 * d:
        raise SystemExit("a particle overlaps the cylinder wall")
    if not args.periodic and np.abs(xyz[:, 1]).max() > 0.5 * args.depth - 0.5 * d:
        raise SystemExit("a particle overlaps a cover")
    dmin = min_distance(xyz, a * 1.05, args.depth if args.periodic else None)
    if dmin <= d:
        raise SystemExit("particles overlap: closest centres %.6g m <= d" % dmin)

    m = args.margin
    if args.periodic:
        ylo, yhi = -0.5 * args.depth, 0.5 * args.depth
    else:
        ylo, yhi = -0.5 * args.depth - m, 0.5 * args.depth + m
    with open(args.out, "w") as f:
        f.write("LIGGGHTS data file: RFB ordered arrangement (paper Fig. 2a), %d particles, "
                "depth %.6g m, %s\n\n" % (N, args.depth, "periodic slice" if args.periodic else "full vessel"))
        f.write("%d atoms\n3 atom types\n\n" % N)
        f.write("%.10g %.10g xlo xhi\n%.10g %.10g ylo yhi\n%.10g %.10g zlo zhi\n\n"
                % (-R - m, R + m, ylo, yhi, -R - m, R + m))
        f.write("Atoms\n\n")
        for i, (x, y, z) in enumerate(xyz, start=1):
            f.write("%d 1 %.10g %.10g %.12g %.12g %.12g\n" % (i, d, rho, x, y, z))
        # Velocities: rigid co-rotation with the vessel (lab frame only; zero in the rotating
        # frame's coordinates) plus a small random velocity that breaks the lattice's symmetry
        # (a perfect lattice keeps its layers planar: they would never touch across y). The
        # random part is the same in both frames (same seed), so both start from one state.
        w = paper_params.omega_for_G(args.corotate, p) if args.corotate > 0.0 else 0.0
        rng = np.random.default_rng(args.seed)
        vr = rng.normal(0.0, args.jitter, size=(N, 3))
        f.write("\nVelocities\n\n")
        for i, ((x, y, z), u) in enumerate(zip(xyz, vr), start=1):
            f.write("%d %.12g %.12g %.12g 0 %.12g 0\n" % (i, w * z + u[0], u[1], -w * x + u[2], w))
    meta = {"N": N, "depth": args.depth, "periodic": bool(args.periodic), "layers": len(ys),
            "spacing": a, "r_min_initial": float(r.min()), "r_max_initial": float(r.max()),
            "closest_centres": float(dmin),
            "corotate_G": args.corotate, "jitter": args.jitter, "seed": args.seed}
    with open(os.path.splitext(args.out)[0] + ".json", "w") as f:
        json.dump(meta, f, indent=1)
    print("make_initial_bed: %d particles, %d layers, r in [%.4f, %.4f] m, closest centres %.4g m -> %s"
          % (N, len(ys), r.min(), r.max(), dmin, args.out))


if __name__ == "__main__":
    main()
