#!/usr/bin/python3
"""cfdDemFoam must stop with a non-zero exit (not a crash) and a FOAM FATAL error (or, for what
LIGGGHTS stops, its ERROR line repeated on the solver's stderr: LIGGGHTS_STOPS) whose text names
the offending entry and value, for each bad couplingProperties value (on the packed-bed case);
for a dictionary entry the error must also name the file (couplingProperties, with its line).
The LIGGGHTS entries (reserved variable names, checkpointsKept, a start from a written time
without its checkpoint) run on tests/cases/single_particle (--case).
Not dictionary entries: the reason when a cell is overfilled with particles, the rank count
when started on 2 ranks without -parallel (the build's MPI launcher, rfbcoating.mpi),
and the file when the frozen particles cannot be read."""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

from rfbcoating import mpi

CASES = {
    "model": ("model           A;", "model           C;", "model C is unknown; valid: A B"),
    "dragModel": ("dragModel       ErgunWenYu;", "dragModel       Stokes;", "dragModel Stokes is unknown; valid:"),
    "voidageMethod": ("voidageMethod   centre;", "voidageMethod   smooth;", "voidageMethod smooth is unknown; valid: centre divided"),
    "minVoidage": ("minVoidage      0;", "minVoidage      1.5;", "minVoidage 1.5 must be in [0, 1)"),
    "fluidVelocity": ("minVoidage      0;", "minVoidage      0;\nfluidVelocity   nearest;", "fluidVelocity nearest is unknown; valid: cell interpolated"),
    "grid": ("grid            { type cartesian; }", "grid            { type polar; }", "grid type polar is unknown; valid: cartesian cylindrical"),
    "particles": ("particles       frozen;", "particles       gas;", "particles gas is unknown; valid: frozen liggghts"),
    "swirl": ("minVoidage      0;", "minVoidage      0;\ndistributor { patch inlet; superficialVelocity 0.3; axis (0 0 1); swirl spin; }",
              "swirl spin is unknown; valid: none vessel slip"),
    "voidageSmoothingLength": ("minVoidage      0;", "minVoidage      0;\nvoidageSmoothingLength -0.001;",
                               "voidageSmoothingLength -0.001 must be >= 0"),
    "superficialVelocity": ("minVoidage      0;", "minVoidage      0;\ndistributor { patch inlet; superficialVelocity -1; axis (0 0 1); }",
                            "superficialVelocity -1 must be > 0"),
    "distributorAxis": ("minVoidage      0;", "minVoidage      0;\ndistributor { patch inlet; superficialVelocity 0.3; axis (0 0 0); }",
                        "axis (0 0 0) has zero length"),
    "distributorDirection": ("minVoidage      0;", "minVoidage      0;\ndistributor { patch inlet; superficialVelocity 0.3; direction (0 0 0); }",
                             "direction (0 0 0) has zero length"),
    "vesselOmega": ("minVoidage      0;", "minVoidage      0;\ndistributor { patch inlet; superficialVelocity 0.3; axis (0 0 1); swirl vessel; }",
                    "swirl vessel needs the vessel's rate: give vesselOmega"),
    "slipVesselOmega": ("minVoidage      0;", "minVoidage      0;\ndistributor { patch inlet; superficialVelocity 0.3; axis (0 0 1); swirl slip; }",
                        "swirl slip needs the vessel's rate: give vesselOmega"),
    "maxCo": ("progress        { interval 0.01; pressureDropFrom inlet; pressureDropTo outlet; }",
              "progress        { interval 0.01; pressureDropFrom inlet; pressureDropTo outlet; maxCo 0; }",
              "progress/maxCo must be > 0"),
    # not a dictionary entry: 50 particles in one 5 mm cell (30 fill it) and no voidage bound
    "overfilledCell": ("minVoidage      0;", "minVoidage      0;", "voidage <= 0 in 1 cells"),
    # not a dictionary entry: mpirun -np 2 without -parallel
    "noParallel": ("minVoidage      0;", "minVoidage      0;", "started on 2 MPI ranks without -parallel"),
    # LIGGGHTS-hosting entries, on the single-particle case (tests/cases/single_particle)
    "reservedVariable": ('particleFile    "$FOAM_CASE/DEM/particles.in";',
                         'particleFile    "$FOAM_CASE/DEM/particles.in";\n        resumed 1;',
                         "variables/resumed: the name is reserved"),
    "checkpointsKept": ("demStepsPerCfdStep  10;", "demStepsPerCfdStep  10;\n    checkpointsKept 0;",
                        "checkpointsKept 0 must be >= 1"),
    # a start from a written time whose particles were never checkpointed (STARTED_LATE)
    "startWithoutCheckpoint": ("demStepsPerCfdStep  10;", "demStepsPerCfdStep  10;",
                               "the run starts at the written time 0.05 s", "checkpoints/dem_0.05.restart"),
    # not a dictionary entry: a particle shot out of the DEM box, which LIGGGHTS deletes silently
    "lostParticle": ("demStepsPerCfdStep  10;", "demStepsPerCfdStep  10;",
                     "1 of 1 particles were lost in the DEM steps to time", "they left the simulation box"),
    # a DEM time step too long for the springs: fix stability/guard stops LIGGGHTS, whose message
    # the solver repeats (LiggghtsHost.C) instead of ending without a word
    "demTimeStepTooLong": ("demStepsPerCfdStep  10;", "demStepsPerCfdStep  10;",
                           "cfdDemFoam: LIGGGHTS stopped the run: ERROR: Fix stability/guard: the DEM time step 0.0001 s",
                           "log.liggghts"),
    # not an error: a particle above the gas mesh (the DEM box is taller) is warned about once, and the
    # run goes on (WARNS)
    "outsideMesh": ("demStepsPerCfdStep  10;", "demStepsPerCfdStep  10;",
                    "1 particles are outside the gas mesh at time", "no gas force acts on them"),
    "frozenFile": ('file "$FOAM_CASE/constant/particles.dat";', 'file "$FOAM_CASE/constant/none.dat";', "cannot read frozen particles from", "constant/none.dat"),
}
PARTICLES = {"overfilledCell": ["0.0101 0.0101 0.0501 0.002"] * 50}
# the DEM script's particles (DEM/particles.in of the single-particle case)
DEM_PARTICLES = {"lostParticle": ["include {common}/paper_dem.in", "include {common}/contact_law.in",
                                  "create_atoms 1 single 0.005 0.005 0.295 units box",
                                  "set atom 1 diameter 0.002 density 1373", "velocity all set 0 0 50 units box",
                                  "fix integr all nve/sphere"],
                 "demTimeStepTooLong": ["include {common}/paper_dem.in", "include {common}/contact_law.in",
                                        "create_atoms 1 single 0.005 0.005 0.05 units box",
                                        "set atom 1 diameter 0.002 density 1373", "fix integr all nve/sphere",
                                        "fix guard all stability/guard"],
                 "outsideMesh": ["include {common}/paper_dem.in", "include {common}/contact_law.in",
                                 "create_atoms 1 single 0.005 0.005 0.25 units box",
                                 "set atom 1 diameter 0.002 density 1373"]}
# a warning, not an error: the run must finish (exit 0) and say it
WARNS = {"outsideMesh"}
# stopped by LIGGGHTS (exit 1 from inside it), not by a FOAM FATAL error: the solver's stderr line
LIGGGHTS_STOPS = {"demTimeStepTooLong"}
NOT_IN_DICTIONARY = {"overfilledCell", "noParallel", "frozenFile", "lostParticle", "demTimeStepTooLong", "outsideMesh"}  # their error names no couplingProperties line
STARTED_LATE = {"startWithoutCheckpoint"}  # 0/ copied to 0.05/, controlDict startTime 0.05


def fatal_errors(out):
    """The text of each FOAM FATAL (IO) ERROR block of the output, up to its 'FOAM exiting/aborting'."""
    blocks, block = [], None
    for line in out.splitlines():
        if "FOAM FATAL" in line:
            block = [line]
            blocks.append(block)
        elif block is not None:
            block.append(line)
            if line.startswith("FOAM exiting") or line.startswith("FOAM aborting"):
                block = None
    return ["\n".join(b) for b in blocks]


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--solver", required=True)
    p.add_argument("--blockmesh", default="/usr/bin/blockMesh")
    p.add_argument("--case", required=True)
    p.add_argument("--project-dir", default="/usr/share/openfoam")
    p.add_argument("--entry", required=True, choices=sorted(CASES))
    a = p.parse_args()
    env = dict(os.environ, WM_PROJECT_DIR=a.project_dir)
    old, new, *expected = CASES[a.entry]
    if not expected or not all(e.strip() for e in expected):
        sys.exit(f"case {a.entry}: an empty expected message would match any error")
    if a.entry not in NOT_IN_DICTIONARY:
        expected.append("/constant/couplingProperties")  # the IO error's "file: ... at line N"
    with tempfile.TemporaryDirectory() as work:
        case = os.path.join(work, "case")
        shutil.copytree(a.case, case)
        with open(os.path.join(case, "constant", "particles.dat"), "w") as f:
            f.write("".join(line + "\n" for line in PARTICLES.get(a.entry, ["0.01 0.01 0.05 0.002"])))
        if a.entry in DEM_PARTICLES:
            common = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases", "common")
            with open(os.path.join(case, "DEM", "particles.in"), "w") as f:
                f.write("".join(line.format(common=os.path.abspath(common)) + "\n" for line in DEM_PARTICLES[a.entry]))
        props = os.path.join(case, "constant", "couplingProperties")
        text = open(props).read()
        if old not in text:
            sys.exit(f"the test case lacks '{old}'")
        open(props, "w").write(text.replace(old, new))
        if a.entry in STARTED_LATE:
            shutil.copytree(os.path.join(case, "0"), os.path.join(case, "0.05"))
            control = os.path.join(case, "system", "controlDict")
            text = open(control).read()
            if "startTime       0;" not in text:
                sys.exit("the test case's controlDict lacks 'startTime       0;'")
            open(control, "w").write(text.replace("startTime       0;", "startTime       0.05;"))
        subprocess.run([a.blockmesh, "-case", case], env=env, capture_output=True, check=True)
        try:
            command = [os.path.abspath(a.solver), "-case", case]
            r = subprocess.run(mpi.command(command, 2) if a.entry == "noParallel" else command, env=env,
                               capture_output=True, text=True, errors="replace", timeout=120)
        except subprocess.TimeoutExpired:
            sys.exit("cfdDemFoam hung")
    out = r.stdout + r.stderr
    if a.entry in WARNS:
        if r.returncode != 0 or not all(e in out for e in expected):
            sys.exit(f"expected exit 0 and {' ... '.join(map(repr, expected))}; got exit {r.returncode}:\n{out[-1500:]}")
        print("ok: exit 0: " + next(l.strip() for l in out.splitlines() if expected[0] in l))
        return
    if r.returncode == 0:
        sys.exit(f"bad {a.entry} accepted")
    if r.returncode < 0 or r.returncode >= 128:  # killed by a signal, directly or through a shell/MPI
        sys.exit(f"crashed (status {r.returncode}) instead of a clean error")
    if a.entry in LIGGGHTS_STOPS:
        line = next((l for l in out.splitlines() if l.startswith("cfdDemFoam: LIGGGHTS stopped the run")), "")
        if not all(e in out for e in expected):
            sys.exit(f"the output does not say {' ... '.join(map(repr, expected))}; it ended:\n{out[-1500:]}")
        print(f"ok: exit {r.returncode}: {line[:200]}")
        return
    errors = fatal_errors(out)
    if not errors:
        sys.exit(f"exit {r.returncode} without a FOAM FATAL error:\n{out[-1500:]}")
    if not any(all(e in error for e in expected) for error in errors):
        sys.exit(f"the error does not say {' ... '.join(map(repr, expected))}; it said:\n{errors[0][:1500]}")
    print(f"ok: exit {r.returncode}: " + errors[0].splitlines()[1 if len(errors[0].splitlines()) > 1 else 0].strip())


if __name__ == "__main__":
    main()
