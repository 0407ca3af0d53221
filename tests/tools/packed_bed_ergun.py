#!/usr/bin/python3
"""Packed bed of frozen particles in a Cartesian column (tests/cases/packed_bed: 20 x 20 x 100 mm,
4 x 4 x 20 cells of 5 mm, flow along +z at U0 = 0.3 m/s): cfdDemFoam's pressure gradient inside
the bed against the paper's drag laws, written here, and the inlet-outlet drop against the
gas' own momentum balance.

Beds (--bed):
  uniform     particles (d 2 mm) on a simple cubic lattice of 2.5 mm fill z in [20, 80] mm: 8 per
              cell, eps = 1 - 8 (pi/6) d^3 / (5 mm)^3 = 0.7319 (the Ergun branch, eps <= 0.8):
              dP/L = 150 mu U0 (1-eps)^2 / (eps^3 d^2) + 1.75 rho U0^2 (1-eps) / (eps^3 d)
  two-layer   the column made 200 mm high (40 cells): the same lattice in z [20, 100] mm, and above
              it, z [100, 180] mm, one lattice plane in two (5 mm along z): 4 per cell, eps = 0.8660 (the Wen & Yu branch, eps > 0.8). In a
              bed at rest, dP/L = n F: n = (1 - eps) / V_p particles per volume, F the Wen & Yu force
              (paper eq. 14, C_D eq. 6) at the interstitial U0 / eps. The bed crosses eps = 0.8,
              the law's switch.
Checks (each fails the test):
  - the gradient between cell layers away from the voidage jumps (uniform: two layers; two-layer:
    six downstream, two upstream) within 0.2 % of the law (measured: 0.001-0.04 %);
  - every cell's voidage exactly the lattice's (written with 10 digits: 1e-9);
  - the gas' momentum balance, from the written fields: (P_in - P_out) A = the drag the gas
    gives the particles, sum rho Ksl V (U - Us) (model A adds the
    particles' -V_p grad P), plus the momentum flux in minus out, within 5e-4 (measured 7e-6 to
    1.4e-4); the inlet-outlet drop against the law over the bed within 8 %
    (measured 4.8-5.3 % uniform, 2.8 % two-layer: the cell velocities next to a voidage jump are
    off the law's U0/eps, so the end cells of the bed drag less; see docs/verification-coupling.md);
  - solid volume and drag exchange conserved to round-off (the solver's own report);
  - on --np N > 1: the run used N ranks.
"""
import argparse
import math
import os
import shutil
import sys

from rfbcoating import mpi
from rfbcoating.openfoam import read_field
from rfbcoating.testing import run_logged as run, work_folder

D, RHO, MU, U0 = 2e-3, 1.205, 1.8e-5, 0.3
CELL, PER_LAYER, AREA = 0.005, 16, 0.02 * 0.02
LAYERS = {"uniform": 20, "two-layer": 40}  # cell layers of the column (5 mm)
GRADIENT_TOL, BALANCE_TOL, DROP_TOL = 0.002, 5e-4, 0.08
VP = math.pi / 6 * D ** 3


def ergun_gradient(eps):
    return 150 * MU * U0 * (1 - eps) ** 2 / (eps ** 3 * D ** 2) + 1.75 * RHO * U0 ** 2 * (1 - eps) / (eps ** 3 * D)


def wen_yu_gradient(eps):
    u = U0 / eps
    re = RHO * eps * D * u / MU
    cd = 24 / re * (1 + 0.15 * re ** 0.687) if re <= 1000 else 0.44
    force = math.pi / 8 * cd * RHO * eps ** -2.65 * u * D * D * u
    return (1 - eps) / VP * force


def beetstra_gradient(eps):
    """Beetstra, van der Hoef & Kuipers (2007): their drag F_d = 3 pi mu d eps u F(phi, Re)
    leaves eps grad P to the gas, so a bed at rest has dP/L = n F_d / eps, n = phi / V_p, at the
    interstitial u = U0 / eps, Re = rho eps d u / mu."""
    phi, u = 1 - eps, U0 / eps
    re = RHO * eps * D * u / MU
    f = (10 * phi / eps ** 2 + eps ** 2 * (1 + 1.5 * phi ** 0.5)
         + 0.413 * re / (24 * eps ** 2) * (1 / eps + 3 * eps * phi + 8.4 * re ** -0.343)
         / (1 + 10 ** (3 * phi) * re ** (-0.5 * (1 + 4 * phi))))
    return phi / VP * 3 * math.pi * MU * D * eps * u * f / eps


def law_gradient(eps, drag="ErgunWenYu"):
    """The paper's switch (eqs. 5, 6): Ergun up to eps = 0.8, Wen & Yu above; or Beetstra's."""
    if drag == "Beetstra":
        return beetstra_gradient(eps)
    return ergun_gradient(eps) if eps <= 0.8 else wen_yu_gradient(eps)


def lattice(bed):
    """Particle centres (x, y, z) and the voidage of each of the 20 cell layers."""
    if bed == "uniform":
        planes = [0.02 + 1.25e-3 + 2.5e-3 * k for k in range(24)]
    else:
        planes = [0.02 + 1.25e-3 + 2.5e-3 * k for k in range(64)]
        planes = [z for z in planes if z < 0.1] + [z for z in planes if z > 0.1][::2]
    centres = [(1.25e-3 + 2.5e-3 * i, 1.25e-3 + 2.5e-3 * j, z) for i in range(8) for j in range(8) for z in planes]
    count = [0] * LAYERS[bed]
    for _, _, z in centres:
        count[int(z // CELL)] += 1
    return centres, [1 - n * VP / (CELL ** 3 * PER_LAYER) for n in count]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--solver", required=True)
    parser.add_argument("--blockmesh", default="/usr/bin/blockMesh")
    parser.add_argument("--case", required=True)
    parser.add_argument("--project-dir", default="/usr/share/openfoam")
    parser.add_argument("--model", choices=("A", "B"), default="A")
    parser.add_argument("--voidage-method", choices=("centre", "divided"), default="centre")
    parser.add_argument("--np", type=int, default=1)
    parser.add_argument("--fluid-velocity", choices=("cell", "interpolated"), default="cell")
    parser.add_argument("--bed", choices=("uniform", "two-layer"), default="uniform")
    parser.add_argument("--drag", choices=("ErgunWenYu", "Beetstra"), default="ErgunWenYu",
                        help="couplingProperties' dragModel and the law the test writes out")
    parser.add_argument("--restart-from", default=None, metavar="LIGGGHTS",
                        help="freeze the particles of a LIGGGHTS restart file written by this binary "
                             "(frozenCoeffs/restart) instead of reading the particle file (uniform bed)")
    parser.add_argument("--keep", help="run in this folder and keep it")
    args = parser.parse_args()
    if args.restart_from and args.bed != "uniform":
        parser.error("--restart-from builds the uniform bed only")
    env = dict(os.environ, WM_PROJECT_DIR=args.project_dir)
    centres, eps_layers = lattice(args.bed)
    with work_folder(args.keep, "packed-bed-") as work:
        case = os.path.join(work, "case")
        shutil.rmtree(case, ignore_errors=True)
        shutil.copytree(args.case, case)
        props = os.path.join(case, "constant", "couplingProperties")
        text = open(props).read()
        for old in ("model           A;", "voidageMethod   centre;", "dragModel       ErgunWenYu;"):
            if old not in text:
                sys.exit(f"{props}: '{old}' not found (the test case changed?)")
        text = text.replace("model           A;", f"model           {args.model};")
        text = text.replace("dragModel       ErgunWenYu;", f"dragModel       {args.drag};")
        text = text.replace("voidageMethod   centre;", f"voidageMethod   {args.voidage_method};\n"
                                                       f"fluidVelocity   {args.fluid_velocity};")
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
            text = text.replace('frozenCoeffs    { file "$FOAM_CASE/constant/particles.dat"; }',
                                'frozenCoeffs    { restart "$FOAM_CASE/bed.restart"; }')
        open(props, "w").write(text)
        if args.bed == "two-layer":
            mesh = os.path.join(case, "system", "blockMeshDict")
            text = open(mesh).read()
            for old, new in (("(0 0 100) (20 0 100) (20 20 100) (0 20 100)", "(0 0 200) (20 0 200) (20 20 200) (0 20 200)"),
                             ("(4 4 20)", "(4 4 40)")):
                if old not in text:
                    sys.exit(f"{mesh}: '{old}' not found (the test case changed?)")
                text = text.replace(old, new)
            open(mesh, "w").write(text)
        with open(os.path.join(case, "constant", "particles.dat"), "w") as f:
            f.write("# x y z d (m)\n" + "".join(f"{x!r} {y!r} {z!r} {D}\n" for x, y, z in centres))
        run([args.blockmesh, "-case", case], env, os.path.join(case, "log.blockMesh"))
        solver = os.path.abspath(args.solver)
        if args.np > 1:
            decompose = os.path.join(case, "system", "decomposeParDict")
            with open(decompose, "w") as f:
                f.write("FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                        f"numberOfSubdomains {args.np};\nmethod simple;\n"
                        f"coeffs {{ n (1 1 {args.np}); }}\n")
            run(["/usr/bin/decomposePar", "-case", case], env, os.path.join(case, "log.decomposePar"))
            command = mpi.command([solver, "-case", case, "-parallel"], args.np)
        else:
            command = [solver, "-case", case]
        log = run(command, env, os.path.join(case, "log.cfdDemFoam"))
        mpi.assert_ranks(log, args.np, os.path.join(case, "log.cfdDemFoam"))
        rows = [l.split() for l in open(os.path.join(case, "postProcessing", "pressureDrop.dat")) if not l.startswith("#")]
        dp = float(rows[-1][1])
        if args.np > 1:
            run(["/usr/bin/reconstructPar", "-case", case, "-latestTime"], env, os.path.join(case, "log.reconstructPar"))
        layers = LAYERS[args.bed]
        fields = {name: layer_values(case, name, layers) for name in ("p", "voidage", "Ksl")}
        uz = layer_values(case, "U", layers, component=2)
        progress = [l for l in log.splitlines() if l.startswith("progress:")]
        if args.restart_from and "frozen particles from the restart" not in log:
            sys.exit("the solver did not read the particles from the LIGGGHTS restart")
        failures = []
        print(progress[-1] if progress else "(no progress line)")
        print(f"model {args.model}, voidage {args.voidage_method}, fluid velocity {args.fluid_velocity}, "
              f"np {args.np}, bed {args.bed}, drag {args.drag}:")

        # the gradient inside each part of the bed, two layers away from its voidage jumps
        # (the cell velocity next to a voidage jump is off U0/eps, by 20 % at a 0.73 | 0.87 jump;
        # the error dies out about 6 cells downstream and 2 upstream)
        parts = [(6, 13)] if args.bed == "uniform" else [(10, 17), (26, 33)]
        for k1, k2 in parts:
            eps = eps_layers[k1]
            gradient = RHO * (fields["p"][k1] - fields["p"][k2]) / ((k2 - k1) * CELL)
            law = law_gradient(eps, args.drag)
            error = abs(gradient - law) / law
            branch = "Beetstra" if args.drag == "Beetstra" else "Ergun" if eps <= 0.8 else "Wen & Yu"
            print(f"  layers {k1}-{k2} (z {(k1 + 0.5) * CELL * 1e3:.1f}-{(k2 + 0.5) * CELL * 1e3:.1f} mm), eps "
                  f"{eps:.4f}: dP/L {gradient:.6g} Pa/m, {branch} {law:.6g} Pa/m, error {100 * error:.3f} %")
            if error > GRADIENT_TOL:
                failures.append(f"pressure gradient at eps {eps:.4f} off {branch} by {100 * error:.3f} % "
                                f"(> {100 * GRADIENT_TOL:g} %)")

        # the whole column: the gas' momentum balance from the written fields
        volume = CELL ** 3 * PER_LAYER
        # per cell: rho Ksl dV (U - Us), Us the K-weighted particle velocity minus the
        # interpolation offset (fluidVelocity interpolated), 0 for the cell value
        latest = latest_time(case)
        ksl, u, us = (read_field(os.path.join(latest, name), layers * PER_LAYER) for name in ("Ksl", "U", "Us"))
        drag = sum(RHO * k * CELL ** 3 * (a[2] - b[2]) for k, a, b in zip(ksl, u, us))
        if args.model == "A":
            # model A: the particles also take -V_p grad P (Gauss linear on the uniform column)
            p = fields["p"]
            drag -= sum((1 - eps_layers[k]) * volume * RHO * (p[k + 1] - p[k - 1]) / (2 * CELL)
                        for k in range(1, layers - 1))
        momentum = RHO * U0 * AREA * (U0 - uz[-1])
        law_total = sum(law_gradient(e, args.drag) * CELL for e in eps_layers if e < 1)
        balance = abs(dp * AREA - (drag + momentum)) / (drag + momentum)
        whole = abs(dp - law_total) / law_total
        print(f"  column: inlet-outlet {dp:.6g} Pa; drag on the particles / A {drag / AREA:.6g} Pa + momentum in - "
              f"out / A {momentum / AREA:.3g} Pa (balance {balance:.2e}); the law over the bed {law_total:.6g} Pa "
              f"(inlet-outlet off it by {100 * whole:.2f} %: the bed ends' jumps)")
        if balance > BALANCE_TOL:
            failures.append(f"inlet-outlet drop off the gas' momentum balance by {balance:.3g} (> {BALANCE_TOL:g})")
        if whole > DROP_TOL:
            failures.append(f"inlet-outlet drop off the law over the bed by {100 * whole:.2f} % (> {100 * DROP_TOL:g} %)")

        # every cell holds whole spheres of the lattice (either method): its voidage is the lattice's
        worst = max(abs(v - e) for v, e in zip(fields["voidage"], eps_layers))
        print(f"  cell voidage: worst deviation from the lattice's {worst:.2e}")
        if worst > 1e-9:  # written with 10 digits (system/controlDict writePrecision)
            failures.append(f"cell voidage off the lattice's by {worst:.3g}")
        # conservation, end to end: solid volume in the cells and drag exchanged both to round-off
        last = progress[-1]
        volume_error = float(last.split("solid volume error ")[1].split(",")[0])
        imbalance = float(last.split("exchange imbalance ")[1].split()[0].rstrip(","))
        if not (0 <= volume_error <= 1e-12) or not (imbalance <= 1e-12):
            failures.append(f"conservation broken: solid volume error {volume_error}, exchange imbalance {imbalance}")
        if failures:
            sys.exit("packed-bed test failed:\n  " + "\n  ".join(failures))
        print("passed")


def latest_time(case):
    times = [d for d in os.listdir(case) if d.replace(".", "").isdigit() and float(d) > 0]
    return os.path.join(case, max(times, key=float))


def layer_values(case, field, layers, component=None):
    """Mean of a field (or of one component) over each layer of 4 x 4 cells, at the last time
    written."""
    values = read_field(os.path.join(latest_time(case), field), layers * PER_LAYER)
    if component is not None:
        values = [v[component] for v in values]
    return [sum(values[PER_LAYER * k:PER_LAYER * (k + 1)]) / PER_LAYER for k in range(layers)]


if __name__ == "__main__":
    main()
