#!/usr/bin/python3
"""ASCII STL walls of the RFB vessel for the lab-frame run (generated at run time, not committed).

cylinder.stl  the vessel wall r = R, y in [-depth/2, depth/2] (atom type 2)
covers.stl    the front and back covers, discs at y = +-depth/2 (atom type 3); not written
              with --periodic (a periodic slice has no covers)
filter.stl    with --filter RF: the bag filter, a cylinder r = RF over the depth (atom type 2),
              for the coupled cases' rotating frame, where it moves at -omega x r

The cylinder is a polygon of --ntheta sides (default 240: its inscribed radius is
R cos(pi/240) = R - 5 um, 0.25 % of a particle diameter; facets 1.6 mm wide), by default one
row of triangles across the depth; the covers are fans of --ntheta triangles from the axis.
LIGGGHTS 3.8's per-step mesh cost grows with the triangle count (measured on the full bed,
10 G: 8900 triangles 0.45 us, 960 triangles 0.23 us per particle-step), while the contact with
a triangle is exact whatever its aspect ratio, so the default mesh is coarse along y and r.
"""
import argparse
import math
import os
import sys

import numpy as np

from rfbcoating import params as paper_params


def write_stl(path, name, triangles):
    with open(path, "w") as f:
        f.write("solid %s\n" % name)
        for t in triangles:
            n = np.cross(t[1] - t[0], t[2] - t[0])
            ln = np.linalg.norm(n)
            n = n / ln if ln > 0 else n
            f.write("  facet normal %.9e %.9e %.9e\n    outer loop\n" % tuple(n))
            for v in t:
                f.write("      vertex %.12e %.12e %.12e\n" % tuple(v))
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid %s\n" % name)


def cylinder(R, y0, y1, ntheta, dy):
    ny = max(1, int(math.ceil((y1 - y0) / dy)))
    th = 2 * math.pi * np.arange(ntheta) / ntheta
    ys = np.linspace(y0, y1, ny + 1)
    tris = []
    for j in range(ny):
        for i in range(ntheta):
            i2 = (i + 1) % ntheta
            a = np.array([R * math.cos(th[i]), ys[j], R * math.sin(th[i])])
            b = np.array([R * math.cos(th[i2]), ys[j], R * math.sin(th[i2])])
            c = np.array([R * math.cos(th[i2]), ys[j + 1], R * math.sin(th[i2])])
            e = np.array([R * math.cos(th[i]), ys[j + 1], R * math.sin(th[i])])
            tris += [(a, b, c), (a, c, e)]
    return tris


def disc(R, y, ntheta_rim, h):
    """Disc of radius R at height y: rings of decreasing vertex count toward the axis."""
    radii = [R]
    counts = [ntheta_rim]
    r = R
    while True:
        r -= h
        if r <= 2 * h:
            break
        n = counts[-1]
        # halve the count when the triangles get twice as narrow as they are tall
        while n > 12 and (2 * math.pi * r / (n / 2)) < 1.5 * h and n % 2 == 0:
            n //= 2
        radii.append(r)
        counts.append(n)
    rings = []
    for r, n in zip(radii, counts):
        th = 2 * math.pi * np.arange(n) / n
        rings.append([np.array([r * math.cos(t), y, r * math.sin(t)]) for t in th])
    tris = []
    for outer, inner in zip(rings[:-1], rings[1:]):
        tris += stitch(outer, inner)
    centre = np.array([0.0, y, 0.0])
    last = rings[-1]
    for i in range(len(last)):
        tris.append((centre, last[i], last[(i + 1) % len(last)]))
    return tris


def stitch(outer, inner):
    """Triangulate the band between two closed rings (vertices in increasing angle from 0)."""
    no, ni = len(outer), len(inner)
    tris = []
    i = j = 0
    while i < no or j < ni:
        # advance the ring whose next vertex comes first in angle
        ao = (i + 1) / no
        ai = (j + 1) / ni
        if j >= ni or (i < no and ao <= ai):
            tris.append((outer[i % no], outer[(i + 1) % no], inner[j % ni]))
            i += 1
        else:
            tris.append((outer[i % no], inner[(j + 1) % ni], inner[j % ni]))
            j += 1
    return tris


def main():
    p = paper_params.read()
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dir", required=True, help="output folder")
    ap.add_argument("--depth", type=float, default=p["depth0"], help="depth along y, m")
    ap.add_argument("--periodic", action="store_true", help="periodic slice: no covers")
    ap.add_argument("--filter", type=float, default=0.0, help="also write filter.stl, a cylinder of this radius (m)")
    ap.add_argument("--ntheta", type=int, default=240, help="sides of the cylinder polygon")
    ap.add_argument("--dy", type=float, default=0.0,
                    help="largest triangle height along y, m (default: one row across the depth)")
    ap.add_argument("--dr", type=float, default=0.0,
                    help="cover ring spacing, m (default: one fan from the axis to the rim)")
    args = ap.parse_args()
    R = p["R"]
    os.makedirs(args.dir, exist_ok=True)
    h = 0.5 * args.depth
    cyl = cylinder(R, -h, h, args.ntheta, args.dy if args.dy > 0 else args.depth)
    write_stl(os.path.join(args.dir, "cylinder.stl"), "cylinder", cyl)
    msg = "make_meshes: cylinder.stl %d triangles" % len(cyl)
    if not args.periodic:
        dr = args.dr if args.dr > 0 else 2 * R
        cov = disc(R, -h, args.ntheta, dr) + disc(R, h, args.ntheta, dr)
        write_stl(os.path.join(args.dir, "covers.stl"), "covers", cov)
        msg += ", covers.stl %d triangles" % len(cov)
    if args.filter > 0:
        if not args.filter < R:
            sys.exit("make_meshes: --filter %g must be below R = %g" % (args.filter, R))
        filt = cylinder(args.filter, -h, h, args.ntheta, args.dy if args.dy > 0 else args.depth)
        write_stl(os.path.join(args.dir, "filter.stl"), "filter", filt)
        msg += ", filter.stl %d triangles" % len(filt)
    print(msg + " -> " + args.dir)


if __name__ == "__main__":
    main()
