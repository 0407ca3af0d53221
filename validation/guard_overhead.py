#!/usr/bin/python3
"""What the stability guards cost per step of a coupled run, counted in instructions by valgrind's
callgrind (repeatable to the instruction for the same binary and input, whatever else the machine
does: no timing noise).

The run: the reduced RFB (cases/rfb-reduced, paper settings) from the 10 G bed, N1 and N2 CFD
steps of 10 DEM steps each. The cost of one step of anything is the difference between the two
runs divided by N2 - N1, so the set-up (OpenFOAM, LIGGGHTS, the mesh) drops out. The guards:

  fix stability/guard          time step against T_d and the deepest overlap, every 100 steps
                               (FixStabilityGuard::end_of_step; also with `every 1`, the worst case)
  lost-particle check          CfdDemCoupling::checkParticlesKept
  non-finite particle check    CfdDemCoupling::checkParticlesFinite
  gas Courant number           Foam::gasCourantNumber

Target (issue 11): each below 1 % of a step. Results: validation/results/guard_overhead.json
(with the command, commit and date); exit 1 when a guard costs 1 % or more.

  validation/guard_overhead.py [--quick] [--steps N1,N2]

--quick: 4 and 8 CFD steps (ctest, label validation): the same assertions on fewer steps."""
import argparse
import datetime
import json
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, ".."))
from rfbcoating import params, runs

DRIVER = os.path.join(ROOT, "cases", "rfb-reduced", "Allrun")
DT = params.read()["dt"]  # the paper's DEM step

GUARDS = {"fix stability/guard (every 100)": "FixStabilityGuard::end_of_step",
          "lost-particle check": "CfdDemCoupling::checkParticlesKept",
          "non-finite particle check": "CfdDemCoupling::checkParticlesFinite",
          "gas Courant number": "gasCourantNumber"}
TARGET = 0.01


def make_case(folder):
    """A complete coupled case of the paper's settings (the driver's, run for 30 CFD steps)."""
    r = subprocess.run([DRIVER, "--umf", "annulus", "--end", "0.0045", "--restart", runs.spun_up_bed(), "--run-dir", folder],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, stdin=subprocess.DEVNULL)
    if r.returncode != 0:
        sys.exit(f"guard_overhead.py: the case driver failed:\n{r.stdout[-2000:]}")


def profile(case, steps, every, out):
    """callgrind of cfdDemFoam for `steps` CFD steps; {function: inclusive Ir} and the total."""
    for entry in os.listdir(case):
        if re.match(r"^[0-9.e+-]+$", entry) and entry != "0":
            shutil.rmtree(os.path.join(case, entry))
    shutil.rmtree(os.path.join(case, "checkpoints"), ignore_errors=True)
    control = os.path.join(case, "system", "controlDict")
    text = open(control).read()
    end = steps * 10 * DT
    text = re.sub(r"\nendTime\s+[^;]+;", f"\nendTime         {end!r};", text)
    text = re.sub(r"\nwriteInterval\s+[^;]+;", f"\nwriteInterval   {end!r};", text)
    open(control, "w").write(text)
    script = os.path.join(case, "DEM", "in.liggghts")
    dem = open(script).read()
    dem = re.sub(r'"fix guard all stability/guard( every \d+)?"$', f'"fix guard all stability/guard every {every}"', dem, flags=re.M)
    open(script, "w").write(dem)
    output = os.path.join(out, f"callgrind.{steps}.{every}")
    env = dict(os.environ, WM_PROJECT_DIR="/usr/share/openfoam")
    r = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={output}",
                        os.path.join(runs.build_bin(), "cfdDemFoam"), "-case", case],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env, stdin=subprocess.DEVNULL)
    if r.returncode != 0 or "\nEnd" not in r.stdout:
        sys.exit(f"guard_overhead.py: cfdDemFoam under callgrind failed (exit {r.returncode}):\n{r.stdout[-2000:]}")
    annotated = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", output],
                               stdout=subprocess.PIPE, text=True, errors="replace").stdout
    total = int(re.search(r"([0-9,]+)\s+\(100\.0%\)\s+PROGRAM TOTALS", annotated).group(1).replace(",", ""))
    found = {}
    for name, symbol in GUARDS.items():
        cost = 0
        for line in annotated.splitlines():
            m = re.match(r"^\s*([0-9,]+)\s+\([^)]*\)\s+\S*?:(.*)$", line)
            if m and symbol in m.group(2) and "'" not in m.group(2):
                cost = max(cost, int(m.group(1).replace(",", "")))
        found[name] = cost
    os.remove(output)
    return total, found


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--steps", default=None, help="N1,N2 CFD steps (default 20,60; quick 4,8)")
    a = p.parse_args()
    try:
        n1, n2 = (int(v) for v in (a.steps or ("4,8" if a.quick else "20,60")).split(","))
    except ValueError:
        sys.exit("guard_overhead.py: --steps expects N1,N2 (two integers)")
    if not 0 < n1 < n2:
        sys.exit("guard_overhead.py: --steps needs 0 < N1 < N2")
    if not shutil.which("valgrind") or not shutil.which("callgrind_annotate"):
        sys.exit("guard_overhead.py: valgrind (callgrind) is not installed: apt-get install valgrind")
    base = os.path.join(ROOT, "validation", "run", "guard-overhead-quick" if a.quick else "guard-overhead")
    case = os.path.join(base, "case")
    os.makedirs(base, exist_ok=True)
    make_case(case)
    rows, failures = {}, []
    for every in (100, 1):
        (t1, g1), (t2, g2) = (profile(case, n, every, base) for n in (n1, n2))
        step = (t2 - t1) / (n2 - n1)
        for name in GUARDS:
            if every == 1 and not name.startswith("fix stability/guard"):
                continue
            label = name if every == 100 else "fix stability/guard (every 1, worst case)"
            share = (g2[name] - g1[name]) / (n2 - n1) / step
            rows[label] = {"instructions_per_cfd_step": (g2[name] - g1[name]) / (n2 - n1), "share_of_step": share}
            print(f"guard_overhead: {label}: {100 * share:.4f} % of a CFD step ({rows[label]['instructions_per_cfd_step']:.4g} "
                  f"of {step:.4g} instructions)")
            if every == 100 and not share < TARGET:
                failures.append(f"{label} costs {100 * share:.3f} % of a step (target < 1 %)")
        rows.setdefault("_step", {})[f"every {every}"] = step
    result = {"command": " ".join(["/usr/bin/python3", os.path.relpath(os.path.abspath(sys.argv[0]), ROOT)] + sys.argv[1:]),
              "commit": runs.git_commit(), "date": datetime.date.today().isoformat(),
              "machine": "instruction counts (valgrind callgrind): independent of load", "cfd_steps": [n1, n2],
              "dem_steps_per_cfd_step": 10, "particles": 3529, "target_share": TARGET, "guards": rows}
    if not a.quick:
        out = os.path.join(ROOT, "validation", "results", "guard_overhead.json")
        with open(out + ".tmp", "w") as f:
            json.dump(result, f, indent=1)
        os.replace(out + ".tmp", out)
        print(f"guard_overhead: wrote {out}")
    for f in failures:
        print("guard_overhead: FAIL " + f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
