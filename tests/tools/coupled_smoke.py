#!/usr/bin/python3
"""The reduced coupled RFB case, short: a 0.1 s DEM spin-up (cases/rfb-dem), then cfdDemFoam
for --end seconds on --np ranks. It must finish and stay bounded: no NaN anywhere in the log,
voidage in (0, 1], no particle lost by LIGGGHTS, every particle inside the vessel
(filter radius - d/2 <= r <= R + d/2), solid volume and drag exchange conserved to round-off,
the gas entering through the distributor equal to u0 A (the bed lies on it: face voidage < 1)."""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def run(command, log):
    result = subprocess.run(command, capture_output=True, text=True, errors="replace", timeout=1500)
    open(log, "w").write(result.stdout + result.stderr)
    if result.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({result.returncode}):\n{(result.stdout + result.stderr)[-3000:]}")
    return result.stdout + result.stderr


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--np", type=int, default=1)
    p.add_argument("--end", type=float, default=0.01)
    p.add_argument("--spinup", type=float, default=0.1)
    p.add_argument("--frame", choices=["rotating", "lab"], default="rotating",
                   help="lab: turning STL cylinder in LIGGGHTS and the gas at rest frame")
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as work:
        dem = os.path.join(work, "dem")
        run([os.path.join(ROOT, "cases", "rfb-dem", "Allrun"), "--spinup", str(a.spinup), "--coat", "0",
             "--frame", a.frame, "--run-dir", dem], os.path.join(work, "log.dem"))
        cfd = os.path.join(work, "cfd")
        out = run([os.path.join(ROOT, "cases", "rfb-reduced", "Allrun"), "--restart", os.path.join(dem, "bed_spunup.restart"),
                   "--end", str(a.end), "--np", str(a.np), "--frame", a.frame, "--umf", "annulus", "--run-dir", cfd], os.path.join(work, "log.cfd"))
        log = open(os.path.join(cfd, "log.cfdDemFoam"), errors="replace").read()
        progress = [l for l in log.splitlines() if l.startswith("progress:")]
        if not progress:
            sys.exit("no progress line: the solver did not run")
        if re.search(r"\bnan\b", log, re.IGNORECASE) or "nan" in out.lower().split():
            sys.exit("NaN in the solver log")
        failures = []
        for line in progress:
            lo, hi = (float(v) for v in re.search(r"voidage (\S+) to (\S+),", line).groups())
            if not (0 < lo <= hi <= 1 + 1e-12):
                failures.append(f"voidage out of (0, 1]: {lo} .. {hi}")
            err = line.split("solid volume error ")[1].split(",")[0]
            if not err.startswith("n/a") and float(err) > 1e-12:
                failures.append(f"solid volume error {err}")
            if float(line.split("exchange imbalance ")[1].split()[0].rstrip(",")) > 1e-12:
                failures.append("exchange imbalance above 1e-12")
            # the inflow is u0/eps on the face: the gas volume entering is u0 A whatever the voidage
            inflow = re.search(r"distributor inflow / \(u0 A\) (\S+)", line)
            if not inflow or abs(float(inflow.group(1)) - 1) > 1e-9:
                failures.append(f"distributor inflow / (u0 A) not 1: {inflow.group(1) if inflow else 'missing'}")
        dumpDir = os.path.join(cfd, "VTK-particles")
        dumps = [f for f in os.listdir(dumpDir) if f.startswith("particles_") and f.endswith(".txt")]
        radii = []
        screen = open(os.path.join(cfd, "screen.liggghts"), errors="replace").read()
        if "Lost atoms" in screen or "ERROR" in screen:
            failures.append("LIGGGHTS lost atoms or stopped")
        for dump in dumps:
            lines = open(os.path.join(dumpDir, dump)).read().splitlines()
            start = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS"))) + 1
            for l in lines[start:]:
                v = l.split()
                radii.append(math.hypot(float(v[1]), float(v[3])))
        if not radii:
            failures.append("no particle dump to check")
        elif (min(radii) < 0.02 - 0.001 - 1e-4 or max(radii) > 0.06 + 0.001 + 1e-4):
            failures.append(f"particles outside the vessel: r from {min(radii)} to {max(radii)}")
        print(progress[-1])
        if failures:
            sys.exit("\n".join(sorted(set(failures))))
        print(f"bounded: {a.frame} frame, np {a.np}, {len(progress)} progress lines, {len(radii)} particle rows checked")


if __name__ == "__main__":
    main()
