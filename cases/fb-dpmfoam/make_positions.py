#!/usr/bin/python3
"""DPMFoam's constant/kinematicCloudPositions from a LIGGGHTS text dump of the settled bed
(cases/fb-paper/run/settle-*/bed_settled.dump: id type radius x y z ...), in increasing LIGGGHTS
id order, so that DPMFoam's origId (its injection order, 0, 1, ...) is the line number; the ids go
to particle_ids.csv (origId,liggghts_id). y is folded into the periodic depth [-D/2, D/2).

    make_positions.py DUMP CASE [--depth D]
"""
import argparse
import os
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dump")
    ap.add_argument("case")
    ap.add_argument("--depth", type=float, default=0.006, help="periodic depth in y, m (default 0.006; 0: none)")
    a = ap.parse_args()
    try:
        with open(a.dump) as f:
            lines = f.readlines()
    except OSError as e:
        sys.exit("make_positions.py: cannot read %s: %s" % (a.dump, e.strerror))
    if len(lines) < 10 or not lines[8].startswith("ITEM: ATOMS"):
        sys.exit("make_positions.py: %s is not a LIGGGHTS text dump (no 'ITEM: ATOMS' on line 9)" % a.dump)
    cols = lines[8].split()[2:]
    missing = [c for c in ("id", "x", "y", "z") if c not in cols]
    if missing:
        sys.exit("make_positions.py: %s has no column '%s'" % (a.dump, missing[0]))
    data = np.loadtxt(lines[9:], ndmin=2)
    data = data[np.argsort(data[:, cols.index("id")])]
    x, y, z = (data[:, cols.index(c)] for c in "xyz")
    if a.depth > 0:
        y = (y + a.depth / 2) % a.depth - a.depth / 2
    out = os.path.join(a.case, "constant", "kinematicCloudPositions")
    with open(out, "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class vectorField; object kinematicCloudPositions; }\n")
        f.write("// %d particles of %s, LIGGGHTS id order (make_positions.py)\n%d\n(\n" % (len(x), a.dump, len(x)))
        for p in zip(x, y, z):
            f.write("(%.9g %.9g %.9g)\n" % p)
        f.write(")\n")
    with open(os.path.join(a.case, "particle_ids.csv"), "w") as f:
        f.write("origId,liggghts_id\n")
        for k, i in enumerate(data[:, cols.index("id")].astype(int)):
            f.write("%d,%d\n" % (k, i))
    print("make_positions.py: %d particles -> %s" % (len(x), out))


if __name__ == "__main__":
    main()
