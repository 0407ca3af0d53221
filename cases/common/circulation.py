#!/usr/bin/python3
"""The paper's circulation estimator (rfbcoating.circulation, docs/design.md#circulation-time)
on a run folder of the coupled cases: the 100 tracked particles' C_m in VTK-particles/tracked.txt.

  circulation.py RUN_DIR [--gap 0.01]    prints the estimator for a run folder
"""
import argparse
import math
import os
import sys

from rfbcoating import circulation
from rfbcoating.openfoam import coupling_value
from rfbcoating.results import ResultsError


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", help="run folder of a coupled case (VTK-particles/tracked.txt)")
    p.add_argument("--gap", type=float, default=None,
                   help="merge re-entries within this time, s (default: a tenth of the vessel period)")
    a = p.parse_args()
    path = os.path.join(a.run, "VTK-particles", "tracked.txt")
    if not os.path.exists(path):
        sys.exit(f"circulation.py: {path} not found (a run of the coupled RFB/FB drivers writes it)")
    dt, omega = coupling_value(a.run, "demTimeStep"), coupling_value(a.run, "vesselOmega")
    if dt is None:
        sys.exit(f"circulation.py: {a.run}/constant/couplingProperties: no demTimeStep")
    try:
        times, cms, _ = circulation.read_tracked(path, dt)
    except ResultsError as e:
        sys.exit(f"circulation.py: {e}")
    period = 2 * math.pi / omega if omega else None
    s = circulation.summary(times, cms, a.gap, period)
    print(" ".join(f"{k} {v:.6g}" if isinstance(v, float) else f"{k} {v}" for k, v in s.items()))
    print("mean by gap: " + ", ".join(f"{g:g} s: {m:.4g} s" for g, m in circulation.sensitivity(times, cms).items()))


if __name__ == "__main__":
    main()
