#!/usr/bin/python3
"""Two-way coupling pinned by closed forms: cfdDemFoam hosting LIGGGHTS on the one-cell column
tests/cases/single_particle (10 x 10 x 200 mm, 20 cells of 10 mm: the gas is one-dimensional).

Scenarios (--scenario):
  settling  one particle (d 2 mm, 1373 kg/m3) falls in still gas of mu 1.8e-2 Pa s (Re ~ 0.02,
            response time 17 ms), 0.3 s: it must reach the terminal velocity of the drag law;
  upflow    the same particle in air (mu 1.8e-5 Pa s, Re ~ 1100) in a uniform upflow set 0.02 m/s
            above its terminal slip, 4 s (about ten response times): it must drift up at the
            law's U - u_slip;
  shares    four particles of 1, 1.5, 2 and 2.5 mm held still in one cell (no integrator) in an
            air upflow of 1 m/s: each must get the law's force for its own size, and the forces
            must arrive at the right particles (the dump pairs id, radius and force).

The closed forms are written here, not taken from the solver: Wen & Yu (paper eq. 14) with the
Schiller-Naumann C_D (eq. 6) at the cell voidage 1 - V_p/V_cell (0.9958 for 2 mm: eps -> 1),
times eps for model A, which adds -V_p grad P (grad P from the written p field, Gauss linear);
model B is the law alone. Every run also checks, independently of the exchange code:
  - momentum: the gas-side sink integrated from the written fields, sum rho Ksl V (U - Us)
    (+ the particles' -V_p grad P in model A), against the sum of the forces LIGGGHTS holds
    (fix cfd/force's global vector, printed by a final `run 0`), to round-off;
  - volume: sum (1 - eps) V of the written voidage against LIGGGHTS' own sum of 4/3 pi r^3;
  - steady column: the inlet-outlet pressure drop times the area against that same force sum
    (what the gas feels is what the particles got) and, when they move, against their weight;
  - on --np 2: both codes ran on two ranks, cut differently (the DEM box is taller than the mesh),
    so the forces crossed ranks.

  coupled_single_particle.py --solver cfdDemFoam --blockmesh blockMesh --project-dir DIR
                             --model A|B --np 1|2 --scenario settling|upflow|shares [--keep DIR]
"""
import argparse
import math
import os
import re
import shutil
import sys

from rfbcoating import mpi
from rfbcoating.openfoam import coupling_value, read_field
from rfbcoating.testing import replace_in, run_logged as run, work_folder

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

RHO_GAS, G, RHO_P = 1.205, 9.81, 1373.0
DRIFT = 0.002  # m/s, upflow: the inflow is set for this rise (a cell of 10 mm in 5 s)
CELL, NCELLS, AREA = 0.01, 20, 1e-4  # m, cells along z, m2
COMMON = os.path.join(ROOT, "cases", "common")

SCENARIOS = {
    # mu (Pa s), end (s), particles [(x, y, z, d)], moving
    "settling": dict(mu=3.8e-3, end=0.1, particles=[(0.005, 0.005, 0.1285, 0.0005)], moving=True),
    "upflow": dict(mu=1.8e-5, end=2.0, particles=[(0.005, 0.005, 0.1225, 0.0005)], moving=True),
    "shares": dict(mu=1.8e-5, end=0.5, u0=1.0, moving=False,
                   particles=[(0.0025, 0.0025, 0.122, 0.001), (0.0075, 0.0025, 0.123, 0.0015),
                              (0.0025, 0.0075, 0.126, 0.002), (0.0075, 0.0075, 0.127, 0.0025)]),
}


def wen_yu_force(eps, slip, d, mu):
    """Paper eq. 14 with eq. 6: F = pi/8 C_D rho eps^-2.65 |s| d^2 s, Re = rho eps d |s| / mu,
    C_D = 24/Re (1 + 0.15 Re^0.687) up to Re = 1000, 0.44 above (N, along s)."""
    if slip == 0:
        return 0.0
    re_p = RHO_GAS * eps * d * abs(slip) / mu
    cd = 24.0 / re_p * (1 + 0.15 * re_p ** 0.687) if re_p <= 1000 else 0.44
    return math.pi / 8 * cd * RHO_GAS * eps ** -2.65 * abs(slip) * d * d * slip


def gas_force(model, eps, slip, d, mu, grad_p):
    """Force of the gas on a particle along z: model A eps F_law - V_p dP/dz, model B F_law."""
    law = wen_yu_force(eps, slip, d, mu)
    return eps * law - math.pi / 6 * d ** 3 * grad_p if model == "A" else law


def terminal_slip(model, eps, d, mu, grad_p, weight):
    """The slip U - V at which the gas force carries the weight (bisection: the force grows
    monotonically with the slip)."""
    lo, hi = 0.0, 1.0
    while gas_force(model, eps, hi, d, mu, grad_p) < weight:
        hi *= 2
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if gas_force(model, eps, mid, d, mu, grad_p) < weight else (lo, mid)
    return 0.5 * (lo + hi)


def cell_of(z):
    return int(z // CELL)


def write_case(case, model, scenario, u0):
    s = SCENARIOS[scenario]
    shutil.copytree(os.path.join(ROOT, "tests", "cases", "single_particle"), case)
    replace_in(os.path.join(case, "constant", "couplingProperties"), "model           A;", f"model           {model};")
    replace_in(os.path.join(case, "constant", "transportProperties"), "nu  1.4938e-05;", f"nu  {s['mu'] / RHO_GAS!r};")
    for key in ("endTime         ", "writeInterval   "):
        replace_in(os.path.join(case, "system", "controlDict"), key + "0.1;", f"{key}{s['end']};")
    replace_in(os.path.join(case, "0", "U"), "(0 0 0)", f"(0 0 {u0!r})")
    lines = [f"# {scenario}: written by tests/tools/coupled_single_particle.py",
             f"include {COMMON}/paper_dem.in", f"include {COMMON}/contact_law.in"]
    creation = []
    for i, (x, y, z, d) in enumerate(s["particles"], 1):
        creation += [f"create_atoms 1 single {x!r} {y!r} {z!r} units box",
                     f"set atom {i} diameter {d!r} density {RHO_P!r}"]
    # a run continued from a checkpoint has its particles from the restart (DEM/in.liggghts)
    lines.append('if "${resumed} == 0" then ' + " ".join(f'"{c}"' for c in creation))
    if s["moving"]:
        lines += [f"fix grav all gravity {G!r} vector 0 0 -1", "fix integr all nve/sphere"]
    open(os.path.join(case, "DEM", "particles.in"), "w").write("\n".join(lines) + "\n")


def last_time_dir(case):
    times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d) and float(d) > 0]
    if not times:
        sys.exit(f"{case}: no time folder written")
    return os.path.join(case, max(times, key=float))


def gauss_gradient(p, k):
    """dp/dz of cell k by Gauss linear on the uniform column (interior cells)."""
    return (p[k + 1] - p[k - 1]) / (2 * CELL)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--solver", required=True)
    ap.add_argument("--blockmesh", default="/usr/bin/blockMesh")
    ap.add_argument("--project-dir", default="/usr/share/openfoam")
    ap.add_argument("--model", choices=("A", "B"), required=True)
    ap.add_argument("--np", type=int, choices=(1, 2), default=1)
    ap.add_argument("--scenario", choices=sorted(SCENARIOS), required=True)
    ap.add_argument("--keep", help="run in this folder and keep it")
    a = ap.parse_args()
    s = SCENARIOS[a.scenario]
    mu = s["mu"]
    env = dict(os.environ, WM_PROJECT_DIR=a.project_dir)
    failures = []
    with work_folder(a.keep, "single-particle-") as work:
        case = os.path.join(work, "case")
        shutil.rmtree(case, ignore_errors=True)
        d0 = s["particles"][0][3]
        eps0 = 1 - math.pi / 6 * d0 ** 3 / CELL ** 3
        mass0 = RHO_P * math.pi / 6 * d0 ** 3
        if "u0" in s:
            u0 = s["u0"]
        elif a.scenario == "upflow":
            # superficial inflow so that the particle drifts up at 0.02 m/s (law alone; the
            # test compares against the law with the solved U and grad P, not against this)
            u0 = eps0 * (terminal_slip("B", eps0, d0, mu, 0.0, mass0 * G) + DRIFT)
        else:
            u0 = 0.0
        write_case(case, a.model, a.scenario, u0)
        run([a.blockmesh, "-case", case], env, os.path.join(case, "log.blockMesh"))
        solver = os.path.abspath(a.solver)
        if a.np > 1:
            with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
                f.write("FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                        f"numberOfSubdomains {a.np};\nmethod simple;\ncoeffs {{ n (1 1 {a.np}); }}\n")
            run(["/usr/bin/decomposePar", "-case", case], env, os.path.join(case, "log.decomposePar"))
            command = mpi.command([solver, "-case", case, "-parallel"], a.np)
        else:
            command = [solver, "-case", case]
        log = run(command, env, os.path.join(case, "log.cfdDemFoam"), timeout=600)
        if a.np > 1:
            run(["/usr/bin/reconstructPar", "-case", case, "-latestTime"], env,
                os.path.join(case, "log.reconstructPar"))
        # both codes on the ranks asked for (OpenFOAM's header, LIGGGHTS' processor grid)
        mpi.assert_ranks(log, a.np, os.path.join(case, "log.cfdDemFoam"))
        screen = os.path.join(case, "screen.liggghts")
        mpi.assert_ranks(open(screen, errors="replace").read(), a.np, screen)

        # LIGGGHTS' side: the final dump (per particle) and the final thermo line (global)
        dump = open(os.path.join(case, "particles_final.txt")).read().splitlines()
        k = next(i for i, l in enumerate(dump) if l.startswith("ITEM: ATOMS"))
        names = dump[k].split()[2:]
        atoms = sorted((dict(zip(names, map(float, l.split()))) for l in dump[k + 1:] if l.strip()),
                       key=lambda q: q["id"])
        if len(atoms) != len(s["particles"]):
            sys.exit(f"{len(atoms)} particles in the final dump, expected {len(s['particles'])}")
        thermo = open(os.path.join(case, "log.liggghts"), errors="replace").read().splitlines()
        header = max(i for i, l in enumerate(thermo) if l.split()[:2] == ["Step", "Time"])
        values = dict(zip(thermo[header].split(), thermo[header + 1].split()))
        solid_dem = float(values["solid"])
        force_dem = [float(values[f"gas[{c}]"]) for c in (1, 2, 3)]

        # the gas' side: fields of the last time
        last = last_time_dir(case)
        eps = read_field(os.path.join(last, "voidage"), NCELLS)
        U = read_field(os.path.join(last, "U"), NCELLS)
        p = read_field(os.path.join(last, "p"), NCELLS)
        ksl = read_field(os.path.join(last, "Ksl"), NCELLS)
        us = read_field(os.path.join(last, "Us"), NCELLS)
        volume = CELL ** 3
        solid_gas = sum((1 - e) * volume for e in eps)
        sink = [sum(RHO_GAS * ksl[c] * volume * (U[c][i] - us[c][i]) for c in range(NCELLS)) for i in range(3)]
        pressure_part = 0.0
        for q in atoms:
            c = cell_of(q["z"])
            if not 1 <= c <= NCELLS - 2:
                failures.append(f"particle {int(q['id'])} left the column's interior (z = {q['z']:.4f} m)")
                continue
            if a.model == "A":
                pressure_part -= math.pi / 6 * (2 * q["radius"]) ** 3 * RHO_GAS * gauss_gradient(p, c)
        sink[2] += pressure_part

        def rel(x, ref):
            return abs(x - ref) / max(abs(ref), 1e-300)

        volume_error = rel(solid_gas, solid_dem)
        balance_error = abs(sink[2] - force_dem[2]) / abs(force_dem[2])
        lateral = max(abs(force_dem[0]), abs(force_dem[1]), abs(sink[0]), abs(sink[1]))
        print(f"model {a.model}, np {a.np}, {a.scenario}: {len(atoms)} particles; solid volume gas "
              f"{solid_gas:.15g} vs LIGGGHTS {solid_dem:.15g} m3 (rel {volume_error:.2e}); z force on the "
              f"particles: LIGGGHTS {force_dem[2]:.15g} N, gas-side sink {sink[2]:.15g} N (rel {balance_error:.2e}); "
              f"lateral {lateral:.2e} N")
        # round-off: the fields are written with 17 digits, the thermo line with 15 (%.17g of a
        # double printed by LIGGGHTS' own format); 1e-12 leaves room for the sums
        if volume_error > 1e-12:
            failures.append(f"solid volume seen by the gas off LIGGGHTS' own by {volume_error:.3g} (> 1e-12)")
        if balance_error > 1e-10:
            failures.append(f"gas-side sink off the forces LIGGGHTS received by {balance_error:.3g} (> 1e-10)")
        if lateral > 1e-12 * abs(force_dem[2]):
            failures.append(f"lateral force {lateral:.3g} N in a one-dimensional column")

        # the gas Courant number of the progress line (GasCourantNumber.C) against its value in a
        # one-dimensional column: cell c passes |phi| in and out, Co = 0.5 (U_in + U_out) A / V dt,
        # with the face velocities between the cell centres' (interstitial U; inlet: u0)
        steps = [l for l in log.splitlines() if l.startswith("progress:")]
        reported = float(re.search(r"gas Courant number ([0-9.eE+-]+)", steps[-1]).group(1)) if steps else math.nan
        cfd_dt = coupling_value(case, "demTimeStep") * coupling_value(case, "demStepsPerCfdStep")
        faces = [u0] + [0.5 * (U[c][2] + U[c + 1][2]) for c in range(NCELLS - 1)] + [U[-1][2]]
        expected_co = max(0.5 * (abs(faces[c]) + abs(faces[c + 1])) / CELL * cfd_dt for c in range(NCELLS))
        print(f"gas Courant number: reported {reported:.6g}, column {expected_co:.6g}")
        if u0 > 0 and not abs(reported - expected_co) <= 0.02 * expected_co:
            failures.append(f"gas Courant number {reported:.6g} off the column's {expected_co:.6g} by more than 2 %")

        # steady column: what the gas lost in pressure is what the particles got
        rows = [l.split() for l in open(os.path.join(case, "postProcessing", "pressureDrop.dat"))
                if not l.startswith("#")]
        dp_area = float(rows[-1][1]) * AREA
        # ... plus the momentum the gas carries in minus what it carries out (the cell velocity
        # downstream of a voidage jump keeps a wiggle of about 1e-3: Rhie-Chow, weak damping at a
        # cell Peclet number of 700) and the viscous stress on the inlet face
        u_in = u0 / 1.0  # inlet voidage 1: interstitial = superficial
        momentum_flux = RHO_GAS * u0 * AREA * (u_in - U[-1][2])
        inlet_stress = -RHO_GAS * (mu / RHO_GAS) * (U[0][2] - u_in) / (0.5 * CELL) * AREA
        column = dp_area + momentum_flux + inlet_stress
        column_error = rel(column, force_dem[2])
        print(f"  gas column: pressure drop x area {dp_area:.10g} N + momentum in - out {momentum_flux:.4g} N "
              f"+ inlet stress {inlet_stress:.3g} N = {column:.10g} N vs the particles' gas force "
              f"{force_dem[2]:.10g} N (rel {column_error:.2e}; pressure drop alone {rel(dp_area, force_dem[2]):.2e})")
        if column_error > COLUMN_TOL[a.scenario]:
            failures.append(f"pressure drop x area off the particles' gas force by {column_error:.3g} "
                            f"(> {COLUMN_TOL[a.scenario]:g})")

        for q in atoms:
            c = cell_of(q["z"])
            if not 1 <= c <= NCELLS - 2:
                continue
            d = 2 * q["radius"]
            grad_p = RHO_GAS * gauss_gradient(p, c)
            if abs(eps[c] - (1 - sum(math.pi / 6 * (2 * o["radius"]) ** 3 for o in atoms
                                     if cell_of(o["z"]) == c) / volume)) > 1e-14:
                failures.append(f"cell {c} voidage {eps[c]!r} is not 1 - (its particles' volume) / V")
            if s["moving"]:
                weight = q["mass"] * G
                slip = terminal_slip(a.model, eps[c], d, mu, grad_p, weight)
                expected = U[c][2] - slip
                error = abs(q["vz"] - expected) / slip
                weight_error = rel(force_dem[2], weight)
                print(f"  particle {int(q['id'])}: cell {c}, eps {eps[c]:.6f}, gas U {U[c][2]:.8g} m/s, "
                      f"V {q['vz']:.8g} m/s; law: slip {slip:.8g} m/s, V {expected:.8g} m/s "
                      f"(error / slip {error:.2e}); gas force / weight {force_dem[2] / weight:.8f}")
                if error > SLIP_TOL[a.scenario]:
                    failures.append(f"velocity {q['vz']:.8g} m/s off the terminal {expected:.8g} m/s by "
                                    f"{error:.3g} of the slip (> {SLIP_TOL[a.scenario]:g})")
                if weight_error > SLIP_TOL[a.scenario]:
                    failures.append(f"gas force {force_dem[2]:.8g} N off the weight {weight:.8g} N "
                                    f"by {weight_error:.3g}")
            else:
                expected = gas_force(a.model, eps[c], U[c][2] - q["vz"], d, mu, grad_p)
                got = q["f_gas[3]"]
                error = rel(got, expected)
                print(f"  particle {int(q['id'])}: d {d * 1e3:.2f} mm, cell {c}, eps {eps[c]:.6f}: force "
                      f"{got:.12g} N, law {expected:.12g} N (rel {error:.2e})")
                if error > FORCE_TOL:
                    failures.append(f"particle {int(q['id'])} (d {d:g} m): force {got!r} N, law {expected!r} N")
        if failures:
            sys.exit("single-particle coupling test failed:\n  " + "\n  ".join(failures))
        print("passed")


# Tolerances, from the measured values (see the test's output and docs/verification-coupling.md)
SLIP_TOL = {"settling": 1e-6, "upflow": 1e-6}
FORCE_TOL = 1e-10  # shares: the lag of K (slip of the previous step) decays to 1.3e-12 in 0.5 s
COLUMN_TOL = {"settling": 1e-6, "upflow": 1e-6, "shares": 1e-6}

if __name__ == "__main__":
    main()
