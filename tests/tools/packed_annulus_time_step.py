#!/usr/bin/python3
"""A steady packed bed must not depend on the gas time step that reached it. A bed spun up for
0.1 s (cases/rfb-dem, in a temporary folder) is frozen in the RFB annulus
(validation/packed_annulus_ergun.py) and run to its steady state at dt 1.5e-4 s (the cases' gas
step) and 1.5e-5 s; the two bed drops must agree within --tolerance (default 7 %).

Measured on the spun-up 2 s bed: 0.911 / 1.020 of Ergun (11.3 % apart) with the pressure
equation's face conductance interpolated linearly, 0.978 / 1.025 (4.8 %) with the harmonic one
the cases set (docs/verification-coupling.md#the-packed-annulus-depended-on-the-gas-time-step).

  tests/tools/packed_annulus_time_step.py --solver build/bin/cfdDemFoam [--tolerance 0.07]"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

from rfbcoating.testing import spun_up_bed

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def ratio(solver, dump, dt):
    command = ["/usr/bin/python3", os.path.join(ROOT, "validation", "packed_annulus_ergun.py"), "--solver", solver,
               "--dump", dump, "--dt", repr(dt)]
    # this tree's package, whatever the site's .pth names
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "python") + os.pathsep + os.environ.get("PYTHONPATH", ""))
    r = subprocess.run(command, capture_output=True, text=True, timeout=900, env=env)
    found = re.search(r"bed drop ([0-9.eE+-]+) Pa .* ratio ([0-9.eE+-]+)", r.stdout)
    if r.returncode != 0 or not found:
        sys.exit(f"FAIL: {' '.join(command)} exited {r.returncode}:\n{(r.stdout + r.stderr)[-2000:]}")
    print(r.stdout.strip().splitlines()[-1])
    return float(found.group(1)), float(found.group(2))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--solver", required=True)
    p.add_argument("--tolerance", type=float, default=0.07)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as work:
        dump = os.path.join(spun_up_bed(work), "bed_spunup.dump")
        coarse, _ = ratio(a.solver, dump, 1.5e-4)
        fine, _ = ratio(a.solver, dump, 1.5e-5)
    change = coarse / fine - 1
    verdict = "PASS" if abs(change) <= a.tolerance else "FAIL"
    print(f"{verdict} steady bed drop at dt 1.5e-4 s against 1.5e-5 s: {coarse:.2f} / {fine:.2f} Pa "
          f"({100 * change:+.1f} %, tolerance {100 * a.tolerance:g} %)")
    return 0 if verdict == "PASS" else 1


if __name__ == "__main__":
    sys.exit(main())
