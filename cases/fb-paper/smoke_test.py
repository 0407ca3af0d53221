#!/usr/bin/python3
"""Smoke test of the coupled FB case (cases/fb-paper): the reduced slice, a short settle
(--settle s of DEM only) and --end s of cfdDemFoam on --np ranks, full inflow at once
(--ramp 0), in a temporary folder (the case's run/ is not touched). It must finish and stay
bounded: no NaN in the solver log, voidage in (0, 1], no particle lost by LIGGGHTS, every
particle inside the box
(|x| <= W/2, 0 <= z <= H, to a particle radius), solid volume and drag exchange conserved to
round-off, pressure drop and coating CSV written, the settled bed height plausible; on --np N > 1
both codes report N ranks.

With --window T0 it is also a physics test: the mean bed pressure drop over [T0, end], once the
bed is fluidized, within --drop-tolerance (5 %) of the bed's weight per distributor area,
N m g / (W L) (buoyancy, 0.09 %, is not in the model: the gas carries no gravity). Measured on
the 10.8 s reduced run: 0.970 +- 0.005 over 0.8 s windows (docs/verification-coupling.md).

  smoke_test.py [--np 1] [--end 0.02] [--settle 0.2] [--window T0] [--keep DIR]
"""
import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

from rfbcoating import mpi
from rfbcoating import params as paper_params

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--np", type=int, default=1)
    p.add_argument("--end", type=float, default=0.02)
    p.add_argument("--settle", type=float, default=0.2)
    p.add_argument("--window", type=float, help="physics check on the mean drop over [WINDOW, end] s")
    p.add_argument("--drop-tolerance", type=float, default=0.05)
    p.add_argument("--keep", help="run in this folder and keep it (default: a temporary one)")
    a = p.parse_args()
    if a.window is not None and not 0 < a.window < a.end:
        p.error("--window must lie inside (0, --end)")
    work = a.keep or tempfile.mkdtemp(prefix="fb-smoke-")
    os.makedirs(work, exist_ok=True)
    try:
        settle, run = os.path.join(work, "settle"), os.path.join(work, "coupled")
        cmd = [os.path.join(HERE, "Allrun"), "--reduced", "--settle", str(a.settle), "--settle-dir", settle,
               "--end", str(a.end), "--np", str(a.np), "--run-dir", run, "--write", str(a.end), "--ramp", "0",
               "--coat-start", "0"]  # the spray on at once: the coating outputs are checked too
        r = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=1500)
        open(os.path.join(work, "log.Allrun"), "w").write(r.stdout + r.stderr)
        if r.returncode != 0:
            sys.exit("%s failed (%d):\n%s" % (" ".join(cmd), r.returncode, (r.stdout + r.stderr)[-3000:]))
        failures = []
        info = dict(l.rstrip("\n").split("=", 1) for l in open(os.path.join(run, "run_info.txt")) if "=" in l)
        H, hbed, N = float(info["height"]), float(info["bed_height"]), int(info["N"])
        if not (0.025 < hbed < 0.045):
            failures.append("settled bed height %.4g m outside (0.025, 0.045)" % hbed)
        log = open(os.path.join(run, "log.cfdDemFoam"), errors="replace").read()
        progress = [l for l in log.splitlines() if l.startswith("progress:")]
        if not progress:
            failures.append("no progress line")
        if re.search(r"\bnan\b", log, re.IGNORECASE):
            failures.append("NaN in the solver log")
        for line in progress:
            lo, hi = (float(v) for v in re.search(r"voidage (\S+) to (\S+),", line).groups())
            if not (0 < lo <= hi <= 1 + 1e-12):
                failures.append("voidage out of (0, 1]: %g .. %g" % (lo, hi))
            err = line.split("solid volume error ")[1].split(",")[0]
            if not err.startswith("n/a") and float(err) > 1e-12:
                failures.append("solid volume error " + err)
            if float(line.split("exchange imbalance ")[1].split()[0].rstrip(",")) > 1e-12:
                failures.append("exchange imbalance above 1e-12")
            # the inflow is u0/eps on the plate: the gas volume entering is u0 A whatever the voidage
            inflow = re.search(r"distributor inflow / \(u0 A\) (\S+)", line)
            if not inflow or abs(float(inflow.group(1)) - 1) > 1e-9:
                failures.append(f"distributor inflow / (u0 A) not 1: {inflow.group(1) if inflow else 'missing'}")
        screen = open(os.path.join(run, "screen.liggghts"), errors="replace").read()
        if "Lost atoms" in screen or "ERROR" in screen:
            failures.append("LIGGGHTS lost atoms or stopped")
        final = os.path.join(run, "VTK-particles", "particles_final.txt")
        lines = open(final).readlines()
        k = [i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")][0]
        names = lines[k].split()[2:]
        rows = [dict(zip(names, map(float, l.split()))) for l in lines[k + 1:] if l.strip()]
        if len(rows) != N:
            failures.append("%d particles in the final dump, expected %d" % (len(rows), N))
        bad = [q for q in rows if abs(q["x"]) > 0.06 + 1e-9 or q["z"] < -1e-9 or q["z"] > H + 1e-9]
        if bad:
            failures.append("%d particles outside the box" % len(bad))
        dp = [l for l in open(os.path.join(run, "postProcessing", "pressureDrop.dat")) if not l.startswith("#")]
        steps = int(round(a.end / (float(info["dt"]) * int(info["steps"]))))
        if abs(len(dp) - steps) > 1:
            failures.append("%d pressure-drop rows, expected %d" % (len(dp), steps))
        if not all(math.isfinite(float(l.split()[1])) for l in dp):
            failures.append("pressure drop not finite")
        coat = list(csv.DictReader(open(os.path.join(run, "postProcessing", "coating.csv"))))
        if not coat:
            failures.append("no coating CSV rows")
        if a.np > 1:
            mpi.assert_ranks(log, a.np, os.path.join(run, "log.cfdDemFoam"))
            mpi.assert_ranks(screen, a.np, os.path.join(run, "screen.liggghts"))
        if a.window is not None:
            # the bed's weight on the distributor (box width x depth), from the particles themselves
            props = open(os.path.join(run, "constant", "couplingProperties")).read()
            depth = float(re.search(r"\bdepth\s+([-+0-9.eE]+)\s*;", props).group(1))
            params = paper_params.read()
            weight = sum(params["rho"] * 4 / 3 * math.pi * q["radius"] ** 3 for q in rows) * params["g0"] / (0.12 * depth)
            late = [float(l.split()[1]) for l in dp if float(l.split()[0]) >= a.window - 1e-9]
            ratio = sum(late) / len(late) / weight
            print(f"physics over [{a.window}, {a.end}] s: mean drop {sum(late) / len(late):.1f} Pa, bed weight / area "
                  f"{weight:.1f} Pa, ratio {ratio:.3f}")
            if abs(ratio - 1) > a.drop_tolerance:
                failures.append(f"fluidized bed drop {ratio:.3f} of its weight (off by more than {100 * a.drop_tolerance:g} %)")
        for f in ("summary.txt", "pressure_drop.png", "coating_cv.png", "bubbling.png", "particles.png"):
            if not os.path.exists(os.path.join(run, f)):
                failures.append("%s missing" % f)
        if failures:
            sys.exit("FB smoke test failed (kept in %s):\n  " % work + "\n  ".join(failures))
        print("FB smoke test passed: np %d, settle %g s (bed %.1f mm), %d CFD steps, %d particles" %
              (a.np, a.settle, hbed * 1e3, len(dp), N))
    except BaseException:
        a.keep = a.keep or work  # keep the evidence
        raise
    finally:
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
