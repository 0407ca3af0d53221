#!/usr/bin/python3
"""Packed bed of frozen particles in a Cartesian column: cfdDemFoam's pressure drop must be
within 2 % of Ergun's, dP/L = 150 mu U0 (1-eps)^2 / (eps^3 d^2) + 1.75 rho U0^2 (1-eps) / (eps^3 d).

Particles on a simple cubic lattice (2.5 mm) fill z in [20, 80] mm: 8 per 5 mm cell, so the
voidage is uniform, 1 - 8 (pi/6) d^3 / (5 mm)^3 = 0.7319."""
import argparse
import math
import os
import shutil
import sys
import tempfile

from logged_run import run

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases", "common"))
from foam_fields import read_field  # noqa: E402

D, RHO, MU, U0 = 2e-3, 1.205, 1.8e-5, 0.3


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--solver", required=True)
    parser.add_argument("--blockmesh", default="/usr/bin/blockMesh")
    parser.add_argument("--case", required=True)
    parser.add_argument("--project-dir", default="/usr/share/openfoam")
    parser.add_argument("--model", default="A")
    parser.add_argument("--voidage-method", default="centre")
    parser.add_argument("--np", type=int, default=1)
    parser.add_argument("--fluid-velocity", default="cell")
    parser.add_argument("--restart-from", default=None, metavar="LIGGGHTS",
                        help="freeze the particles of a LIGGGHTS restart file written by this binary "
                             "(frozenCoeffs/restart) instead of reading the particle file")
    args = parser.parse_args()
    env = dict(os.environ, WM_PROJECT_DIR=args.project_dir)
    with tempfile.TemporaryDirectory() as work:
        case = os.path.join(work, "case")
        shutil.copytree(args.case, case)
        props = os.path.join(case, "constant", "couplingProperties")
        text = open(props).read().replace("model           A;", f"model           {args.model};")
        text = text.replace("voidageMethod   centre;", f"voidageMethod   {args.voidage_method};\n"
                                                       f"fluidVelocity   {args.fluid_velocity};")
        open(props, "w").write(text)
        if args.restart_from:
            # the same lattice, made by LIGGGHTS and frozen from its restart file
            with open(os.path.join(case, "in.lattice"), "w") as f:
                f.write("atom_style granular\natom_modify map array\nnewton off\ncommunicate single vel yes\n"
                        "units si\nregion box block 0 0.02 0 0.02 0 0.1 units box\ncreate_box 1 box\n"
                        "lattice sc 0.0025 origin 0.5 0.5 0.5\n"
                        "region bed block 0 0.02 0 0.02 0.02 0.08 units box\ncreate_atoms 1 region bed\n"
                        f"set group all diameter {D} density 1373\nwrite_restart {case}/bed.restart\n")
            run([os.path.abspath(args.restart_from), "-in", os.path.join(case, "in.lattice"), "-log", "none",
                 "-screen", os.path.join(case, "screen.lattice")], env, os.path.join(case, "log.lattice"))
            text = open(props).read().replace('frozenCoeffs    { file "$FOAM_CASE/constant/particles.dat"; }',
                                              'frozenCoeffs    { restart "$FOAM_CASE/bed.restart"; }')
            open(props, "w").write(text)
        with open(os.path.join(case, "constant", "particles.dat"), "w") as f:
            f.write("# x y z d (m)\n")
            for i in range(8):
                for j in range(8):
                    for k in range(24):
                        f.write(f"{1.25e-3 + 2.5e-3 * i} {1.25e-3 + 2.5e-3 * j} {0.02 + 1.25e-3 + 2.5e-3 * k} {D}\n")
        run([args.blockmesh, "-case", case], env, os.path.join(case, "log.blockMesh"))
        if args.np > 1:
            decompose = os.path.join(case, "system", "decomposeParDict")
            with open(decompose, "w") as f:
                f.write("FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                        f"numberOfSubdomains {args.np};\nmethod simple;\n"
                        f"coeffs {{ n (1 1 {args.np}); }}\n")
            run(["/usr/bin/decomposePar", "-case", case], env, os.path.join(case, "log.decomposePar"))
            command = ["mpirun", "--allow-run-as-root", "-np", str(args.np), os.path.abspath(args.solver),
                       "-case", case, "-parallel"]
        else:
            command = [os.path.abspath(args.solver), "-case", case]
        log = run(command, env, os.path.join(case, "log.cfdDemFoam"))
        rows = [l.split() for l in open(os.path.join(case, "postProcessing", "pressureDrop.dat")) if not l.startswith("#")]
        dp = float(rows[-1][1])
        if args.np > 1:
            run(["/usr/bin/reconstructPar", "-case", case, "-latestTime"], env, os.path.join(case, "log.reconstructPar"))
        layers = layer_pressure(case)
        voidage = layer_values(case, "voidage")
        progress = [l for l in log.splitlines() if l.startswith("progress:")]
        if args.restart_from and "frozen particles from the restart" not in log:
            sys.exit("the solver did not read the particles from the LIGGGHTS restart")
    eps = 1 - 8 * math.pi / 6 * D ** 3 / 0.005 ** 3
    ergun = 150 * MU * U0 * (1 - eps) ** 2 / (eps ** 3 * D ** 2) + 1.75 * RHO * U0 ** 2 * (1 - eps) / (eps ** 3 * D)
    # Inside the bed, between the layers of cell centres at z = 32.5 and 67.5 mm (cells 6, 13):
    # the bed's own resistance, away from the two voidage jumps at its ends.
    gradient = RHO * (layers[6] - layers[13]) / 0.035
    error = abs(gradient - ergun) / ergun
    whole = abs(dp - 0.06 * ergun) / (0.06 * ergun)
    print(progress[-1] if progress else "(no progress line)")
    print(f"model {args.model}, voidage {args.voidage_method}, fluid velocity {args.fluid_velocity}, np {args.np}: eps {eps:.4f}; inside the bed "
          f"dP/L {gradient:.5g} Pa/m, Ergun {ergun:.5g} Pa/m, error {100 * error:.3f} %; inlet-outlet "
          f"{dp:.5g} Pa vs Ergun over 60 mm {0.06 * ergun:.5g} Pa ({100 * whole:.2f} %, the bed ends' jumps)")
    # The lattice puts 8 particles (whole spheres, for either method) in each bed cell.
    bed_layers = [k for k in range(20) if 0.02 < 0.0025 + 0.005 * k < 0.08]
    worst = max(abs(voidage[k] - (eps if k in bed_layers else 1.0)) for k in range(20))
    print(f"cell voidage: {len(bed_layers)} bed layers at {eps:.12f}, the rest 1: worst deviation {worst:.2e}")
    if worst > 1e-9:  # the field is written with 10 digits (system/controlDict writePrecision)
        sys.exit(f"cell voidage off the lattice's {eps:.12f} (or 1 outside the bed) by {worst:.3g}")
    if error > 0.02:
        sys.exit(f"pressure gradient in the bed off Ergun by {100 * error:.2f} % (> 2 %)")
    # Conservation, end to end: solid volume in the cells and drag exchanged both to round-off.
    last = progress[-1]
    volume_error = float(last.split("solid volume error ")[1].split(",")[0])
    imbalance = float(last.split("exchange imbalance ")[1].split()[0])
    if not (0 <= volume_error <= 1e-12) or not (imbalance <= 1e-12):
        sys.exit(f"conservation broken: solid volume error {volume_error}, exchange imbalance {imbalance}")


def layer_pressure(case):
    """Mean kinematic p of each of the 20 layers of 4 x 4 cells, from the last time written."""
    return layer_values(case, "p")


def layer_values(case, field):
    """Mean of a scalar field over each of the 20 layers of 4 x 4 cells, last time written."""
    times = [d for d in os.listdir(case) if d.replace(".", "").isdigit() and float(d) > 0]
    latest = max(times, key=float)
    values = read_field(os.path.join(case, latest, field), 320)
    return [sum(values[16 * k:16 * (k + 1)]) / 16 for k in range(20)]


if __name__ == "__main__":
    main()
