#!/usr/bin/python3
"""cfdDemFoam must stop with a non-zero exit and a message naming the dictionary entry for each
bad couplingProperties value (on the packed-bed case), and with the reason when a cell is
overfilled with particles."""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

CASES = {
    "model": ("model           A;", "model           C;", "model C is unknown"),
    "dragModel": ("dragModel       ErgunWenYu;", "dragModel       Stokes;", "dragModel Stokes is unknown"),
    "voidageMethod": ("voidageMethod   centre;", "voidageMethod   smooth;", "voidageMethod smooth is unknown"),
    "minVoidage": ("minVoidage      0;", "minVoidage      1.5;", "minVoidage 1.5 must be in [0, 1)"),
    "fluidVelocity": ("minVoidage      0;", "minVoidage      0;\nfluidVelocity   nearest;", "fluidVelocity nearest is unknown"),
    "grid": ("grid            { type cartesian; }", "grid            { type polar; }", "grid type polar is unknown"),
    "particles": ("particles       frozen;", "particles       gas;", "particles gas is unknown"),
    "swirl": ("minVoidage      0;", "minVoidage      0;\ndistributor { patch inlet; superficialVelocity 0.3; axis (0 0 1); swirl spin; }",
              "swirl spin is unknown"),
    "superficialVelocity": ("minVoidage      0;", "minVoidage      0;\ndistributor { patch inlet; superficialVelocity -1; axis (0 0 1); }",
                            "superficialVelocity -1 must be > 0"),
    "distributorAxis": ("minVoidage      0;", "minVoidage      0;\ndistributor { patch inlet; superficialVelocity 0.3; axis (0 0 0); }",
                        "has zero length"),
    "distributorDirection": ("minVoidage      0;", "minVoidage      0;\ndistributor { patch inlet; superficialVelocity 0.3; direction (0 0 0); }",
                             "direction (0 0 0) has zero length"),
    "vesselOmega": ("minVoidage      0;", "minVoidage      0;\ndistributor { patch inlet; superficialVelocity 0.3; axis (0 0 1); swirl vessel; }",
                    "swirl vessel needs the vessel's rate"),
    # not a dictionary entry: 50 particles in one 5 mm cell (30 fill it) and no voidage bound
    "overfilledCell": ("minVoidage      0;", "minVoidage      0;", "voidage <= 0 in 1 cells"),
    # not a dictionary entry: mpirun -np 2 without -parallel
    "noParallel": ("minVoidage      0;", "minVoidage      0;", "started on 2 MPI ranks without -parallel"),
    "frozenFile": ('file "$FOAM_CASE/constant/particles.dat";', 'file "$FOAM_CASE/constant/none.dat";', "cannot read frozen particles"),
}
PARTICLES = {"overfilledCell": ["0.0101 0.0101 0.0501 0.002"] * 50}


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--solver", required=True)
    p.add_argument("--blockmesh", default="/usr/bin/blockMesh")
    p.add_argument("--case", required=True)
    p.add_argument("--project-dir", default="/usr/share/openfoam")
    p.add_argument("--entry", required=True, choices=sorted(CASES))
    a = p.parse_args()
    env = dict(os.environ, WM_PROJECT_DIR=a.project_dir)
    old, new, expected = CASES[a.entry]
    with tempfile.TemporaryDirectory() as work:
        case = os.path.join(work, "case")
        shutil.copytree(a.case, case)
        with open(os.path.join(case, "constant", "particles.dat"), "w") as f:
            f.write("".join(line + "\n" for line in PARTICLES.get(a.entry, ["0.01 0.01 0.05 0.002"])))
        props = os.path.join(case, "constant", "couplingProperties")
        text = open(props).read()
        if old not in text:
            sys.exit(f"the test case lacks '{old}'")
        open(props, "w").write(text.replace(old, new))
        subprocess.run([a.blockmesh, "-case", case], env=env, capture_output=True, check=True)
        try:
            launch = ["mpirun", "--allow-run-as-root", "-np", "2"] if a.entry == "noParallel" else []
            r = subprocess.run(launch + [os.path.abspath(a.solver), "-case", case], env=env, capture_output=True,
                               text=True, errors="replace", timeout=120)
        except subprocess.TimeoutExpired:
            sys.exit("cfdDemFoam hung")
    out = r.stdout + r.stderr
    if r.returncode == 0:
        sys.exit(f"bad {a.entry} accepted")
    if r.returncode < 0 or r.returncode >= 128:  # killed by a signal, directly or through a shell/MPI
        sys.exit(f"crashed (status {r.returncode}) instead of a clean error")
    if expected not in out:
        sys.exit(f"error does not say '{expected}':\n{out[-1500:]}")
    print(f"ok: exit {r.returncode}: {expected}")


if __name__ == "__main__":
    main()
