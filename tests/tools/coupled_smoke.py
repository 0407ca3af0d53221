#!/usr/bin/python3
"""The reduced coupled RFB case, short: a 0.1 s DEM spin-up (cases/rfb-dem), then cfdDemFoam
for --end seconds on --np ranks. It must finish and stay bounded: no NaN anywhere in the log,
voidage in (0, 1], no particle lost by LIGGGHTS, every particle inside the vessel
(filter radius - d/2 <= r <= R + d/2), solid volume and drag exchange conserved to round-off,
the gas entering through the distributor equal to u0 A (the bed lies on it: face voidage < 1).

With --window T0 it is also a physics test, on the mean over [T0, end] (past the inflow ramp):
  - the bed pressure drop within --drop-tolerance (10 %) of the fully fluidized value of the bed
    as it turns: sum_j m_j (omega + v_theta,j / r_j)^2 / (2 pi L) (the radial balance
    dP/dr = n m Omega^2 r of a fluidized bed, integrated over the annulus; Omega the particle's
    own rate: the slice's bed turns faster than the vessel, docs/verification-coupling.md), from
    the particle dumps in the window;
  - under 1 % of the particles within 5 mm of the bag filter in every dump of the window.
On --np N > 1 both codes must report N ranks."""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

from rfbcoating import mpi
from rfbcoating import params as paper_params
from rfbcoating.bed_load import turning_bed
from rfbcoating.runs import dem_clock

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def run(command, log):
    result = subprocess.run(command, capture_output=True, text=True, errors="replace", timeout=1500)
    open(log, "w").write(result.stdout + result.stderr)
    if result.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({result.returncode}):\n{(result.stdout + result.stderr)[-3000:]}")
    return result.stdout + result.stderr


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--np", type=int, default=1)
    p.add_argument("--end", type=float, default=0.01)
    p.add_argument("--spinup", type=float, default=0.1)
    p.add_argument("--frame", choices=["rotating", "lab"], default="rotating",
                   help="lab: turning STL cylinder in LIGGGHTS and the gas at rest frame")
    p.add_argument("--window", type=float, help="physics checks on the mean over [WINDOW, end] s")
    p.add_argument("--drop-tolerance", type=float, default=0.10)
    a = p.parse_args()
    if a.window is not None and not 0 < a.window < a.end:
        p.error("--window must lie inside (0, --end)")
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
        if a.np > 1:
            mpi.assert_ranks(log, a.np, os.path.join(cfd, "log.cfdDemFoam"))
            mpi.assert_ranks(screen, a.np, os.path.join(cfd, "screen.liggghts"))
        if a.window is not None:
            failures += physics(cfd, dumpDir, dumps, a)
        print(progress[-1])
        if failures:
            sys.exit("\n".join(sorted(set(failures))))
        print(f"bounded: {a.frame} frame, np {a.np}, {len(progress)} progress lines, {len(radii)} particle rows checked")


def physics(cfd, dump_dir, dumps, a):
    """The drop against the fully fluidized value of the turning bed, and the filter kept clear."""
    failures = []
    props = open(os.path.join(cfd, "constant", "couplingProperties")).read()
    # the vessel's rate: the frame's in the rotating frame, liggghtsCoeffs/variables' in the lab
    omega = float(re.search(r"frame\s*\{\s*omega\s*\(\s*\S+\s+(\S+)\s+\S+\s*\)", props).group(1)) \
        if a.frame == "rotating" else float(re.search(r"vesselOmega\s+([-+0-9.eE]+)\s*;", props).group(1))
    depth = float(re.search(r"\bdepth\s+([-+0-9.eE]+)\s*;", props).group(1))
    filter_radius = float(re.search(r"filterRadius\s+([-+0-9.eE]+)\s*;", props).group(1))
    rho_p = paper_params.read()["rho"]
    rows = [l.split() for l in open(os.path.join(cfd, "postProcessing", "pressureDrop.dat")) if not l.startswith("#")]
    drops = [float(r[1]) for r in rows if float(r[0]) >= a.window - 1e-9]
    mean_drop = sum(drops) / len(drops)
    full, near, swirl, still = [], [], [], []
    for name in dumps:
        lines = open(os.path.join(dump_dir, name)).read().splitlines()
        k = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
        names = lines[k].split()[2:]
        t = coupled_time(lines, cfd)
        if t is None or t < a.window - 1e-9:
            continue
        rows = [dict(zip(names, map(float, l.split()))) for l in lines[k + 1:] if l.strip()]
        load = turning_bed(rows, omega if a.frame == "rotating" else 0.0, omega, depth, rho_p, filter_radius)
        full.append(load["full"])
        near.append(load["near_filter"])
        swirl.append(load["slip"])
        still.append(load["at_vessel_rate"])
    count = len(full)
    if not count:
        return [f"no particle dump in the window [{a.window}, {a.end}] s"]
    full_mean = sum(full) / len(full)
    ratio = mean_drop / full_mean
    print(f"physics over [{a.window}, {a.end}] s: drop {mean_drop:.1f} Pa, fully fluidized (the bed as it turns: "
          f"{count} dumps, mean v_theta relative to the vessel {sum(swirl) / len(swirl):+.3f} m/s) {full_mean:.1f} Pa, "
          f"ratio {ratio:.3f} (at the vessel's rate {sum(still) / len(still):.1f} Pa, ratio "
          f"{mean_drop * len(still) / sum(still):.3f}); within 5 mm of the filter: at most {100 * max(near):.2f} % of the particles")
    if abs(ratio - 1) > a.drop_tolerance:
        failures.append(f"bed pressure drop {mean_drop:.1f} Pa off the fully fluidized {full_mean:.1f} Pa by "
                        f"{100 * abs(ratio - 1):.1f} % (> {100 * a.drop_tolerance:g} %)")
    if max(near) >= 0.01:
        failures.append(f"{100 * max(near):.2f} % of the particles within 5 mm of the filter (>= 1 %)")
    return failures


def coupled_time(lines, cfd):
    """Time of a dump on the coupled run's clock (s): the DEM clock at its step
    (rfbcoating.runs.dem_clock: not step x dt when the DEM step changed since step 0), minus the
    clock origin (the spin-up's end) of couplingProperties."""
    props = open(os.path.join(cfd, "constant", "couplingProperties")).read()
    dt = float(re.search(r"demTimeStep\s+([-+0-9.eE]+)\s*;", props).group(1))
    origin = float(re.search(r"clockOrigin\s+([-+0-9.eE]+)\s*;", props).group(1))
    step = int(lines[lines.index("ITEM: TIMESTEP") + 1])
    return dem_clock(cfd, dt)(step) - origin


if __name__ == "__main__":
    main()
