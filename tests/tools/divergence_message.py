#!/usr/bin/python3
"""A run that diverges stops with a message, not a crash: an empty RFB annulus (no particles) in
the rotating frame with the distributor's `swirl slip` (the inflow takes the tangential velocity
of the cell next to it, which the empty vessel feeds back: the gas solve diverges within 0.1 s,
a known instability of that condition without a bed). OpenFOAM's trap stops it at the first
NaN or overflow; cfdDemFoam must then say where (the gas solve) and when (a time step and t),
exit with status 3, and not die by a signal.

  divergence_message.py --solver BIN/cfdDemFoam [--blockmesh B] [--project-dir D] [--keep DIR]"""
import argparse
import os
import re
import subprocess
import sys

from rfbcoating.testing import make_annulus_case, work_folder

PROPERTIES = ("model A;\nviscous true;\ndragModel ErgunWenYu;\nvoidageMethod centre;\nminVoidage 0;\n"
              "grid { type cylindrical; origin (0 0 0); axis (0 1 0); reference (1 0 0); }\n"
              "frame { omega (0 40.435 0); origin (0 0 0); }\n"
              "distributor { patch inlet; superficialVelocity 4.3; axis (0 1 0); swirl slip; vesselOmega (0 40.435 0); rampTime 0.1; }\n"
              'particles frozen;\nfrozenCoeffs { file "$FOAM_CASE/constant/particles.dat"; }\n'
              "progress { interval 0.01; pressureDropFrom inlet; pressureDropTo outlet; }\n")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--solver", required=True)
    p.add_argument("--blockmesh", default="/usr/bin/blockMesh")
    p.add_argument("--project-dir", default="/usr/share/openfoam")
    p.add_argument("--keep")
    a = p.parse_args()
    env = dict(os.environ, WM_PROJECT_DIR=a.project_dir)
    env.pop("RFB_FPE_TRACE", None)
    with work_folder(a.keep, "divergence-") as work:
        case = os.path.join(work, "case")
        make_annulus_case(case, PROPERTIES, [], 0.3, 1.5e-4,
                          ["--filter", "0.02", "--depth", "0.006", "--nr", "12", "--grading", "0.5", "--periodic", "--nz", "1"],
                          a.blockmesh, env)
        r = subprocess.run([os.path.abspath(a.solver), "-case", case], env=env, capture_output=True, text=True,
                           errors="replace", timeout=600)
    out = r.stdout + r.stderr
    if r.returncode == 0:
        sys.exit("the empty vessel with swirl slip ran to the end: the divergence this test relies on is gone "
                 "(then find another diverging case for it)")
    if r.returncode != 3:
        sys.exit(f"exit status {r.returncode}, expected 3 (our floating-point report; negative: killed by a signal):\n{out[-2000:]}")
    m = re.search(r"cfdDemFoam: floating-point exception \(.*?\) in (.+?), time step (\d+), t = (\S+) s\.", out)
    if not m:
        sys.exit(f"no 'cfdDemFoam: floating-point exception ... in <part>, time step N, t = T s.' line:\n{out[-2000:]}")
    if m.group(1) != "the gas solve (momentum, pressure)":
        sys.exit(f"the report names {m.group(1)!r}, expected the gas solve")
    print(f"ok: exit 3: {m.group(0)}")


if __name__ == "__main__":
    main()
