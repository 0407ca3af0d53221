#!/usr/bin/python3
"""Gas-side frame terms of cfdDemFoam against the analytic annulus flow (no particles).

Gas enters the RFB annulus at r = R radially inward at u0, with or without the vessel's swirl,
and leaves at the filter r = r_f. Steady, axisymmetric, with slip/cyclic front and back: the
lab-frame flow is a sink plus a free vortex, irrotational, so it is exact for the Euler and the
Navier-Stokes equations alike:
    u_r = -u0 R / r,   u_theta(lab) = Gamma / r   (Gamma = omega R^2 for swirl vessel, 0 for none)
    p(r) - p(r_f) = (|u(r_f)|^2 - |u(r)|^2) / 2                   (kinematic, Bernoulli)
Seen from the frame turning at omega the same flow has u_theta(rel) = Gamma / r - omega r and
the same static pressure; the solver gets there only if its Coriolis and centrifugal terms
(UEqn.H) and the transformed inflow (setDistributorInflow.H) are right. Checked, ring by ring
(each ring of cells averaged) from the --skip-outlet'th ring outward (the zeroGradient U
outlet is first order): u_r and u_theta to --tolerance of the largest speed, the pressure rise
to --tolerance of the whole rise; with --compare-frames also the other frame's run on the same
mesh, to --frame-tolerance."""
import argparse
import math
import os
import re
import shutil
import sys
import tempfile

from rfbcoating.openfoam import read_field
from rfbcoating.testing import make_annulus_case, run_logged as run

R, R_F, DEPTH, U0, OMEGA = 0.06, 0.02, 0.006, 5.0, 40.43513323831146


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--solver", required=True)
    p.add_argument("--blockmesh", default="/usr/bin/blockMesh")
    p.add_argument("--postprocess", default="/usr/bin/postProcess")
    p.add_argument("--project-dir", default="/usr/share/openfoam")
    p.add_argument("--frame", choices=["rotating", "lab"], required=True)
    p.add_argument("--swirl", choices=["none", "vessel"], required=True)
    p.add_argument("--inviscid", action="store_true")
    p.add_argument("--nr", type=int, default=24)
    p.add_argument("--ntheta", type=int, default=60)
    p.add_argument("--end", type=float, default=0.03)
    p.add_argument("--tolerance", type=float, default=0.02)
    p.add_argument("--skip-outlet", type=int, default=2, help="rings of cells at the outlet left out of the check")
    p.add_argument("--compare-frames", action="store_true",
                   help="also run the other frame on the same mesh and compare the two (lab-frame velocities)")
    p.add_argument("--frame-tolerance", type=float, default=0.01)
    p.add_argument("--keep", metavar="DIR", help="run in DIR and keep it")
    a = p.parse_args()
    env = dict(os.environ, WM_PROJECT_DIR=a.project_dir)
    work = a.keep or tempfile.mkdtemp()
    try:
        case = os.path.join(work, "case")
        make_annulus_case(case, properties(a), [], a.end, 2.5e-5,
                          ["--filter", str(R_F), "--depth", str(DEPTH), "--nr", str(a.nr), "--ntheta", str(a.ntheta),
                           "--nz", "1", "--grading", "1", "--periodic"], a.blockmesh, env)
        run([os.path.abspath(a.solver), "-case", case], env, os.path.join(case, "log.cfdDemFoam"))
        run([a.postprocess, "-case", case, "-func", "writeCellCentres", "-latestTime"], env,
            os.path.join(case, "log.writeCellCentres"))
        latest = max((d for d in os.listdir(case) if re.fullmatch(r"[0-9.e-]+", d) and float(d) > 0), key=float)
        check(case, latest, a)
    finally:
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)


def properties(a):
    """couplingProperties of the gas-only run: no particles, inflow at u0, the run's frame."""
    gas_omega = OMEGA if a.frame == "rotating" else 0.0
    return (f"model A;\nviscous {'false' if a.inviscid else 'true'};\ndragModel ErgunWenYu;\n"
            "voidageMethod centre;\nminVoidage 0;\n"
            "grid { type cylindrical; origin (0 0 0); axis (0 1 0); reference (1 0 0); }\n"
            f"frame {{ omega (0 {gas_omega!r} 0); origin (0 0 0); }}\n"
            f"distributor {{ patch inlet; superficialVelocity {U0}; axis (0 1 0); swirl {a.swirl}; "
            f"vesselOmega (0 {OMEGA!r} 0); rampTime 0; }}\n"
            'particles frozen;\nfrozenCoeffs { file "$FOAM_CASE/constant/particles.dat"; }\n'
            "progress { interval 0.01; pressureDropFrom inlet; pressureDropTo outlet; }\n")


def analytic(r, swirl, frame):
    """(u_theta seen from the run's frame, kinematic p relative to the filter) at radius r."""
    gamma = OMEGA * R * R if swirl == "vessel" else 0.0
    speed2 = lambda x: (U0 * R / x) ** 2 + (gamma / x) ** 2
    u_theta = gamma / r - (OMEGA * r if frame == "rotating" else 0.0)
    return u_theta, 0.5 * (speed2(R_F) - speed2(r))


def profile(case, time):
    """Rows (r, u_r, u_theta, p) of the run, averaged over each ring of cells (axisymmetric flow)."""
    centres = read_field(os.path.join(case, time, "C"))
    velocity = read_field(os.path.join(case, time, "U"))
    pressure = read_field(os.path.join(case, time, "p"))
    rings = {}
    for c, u, pk in zip(centres, velocity, pressure):
        r = math.hypot(c[0], c[2])
        # theta is right-handed about +y (rfb_mesh.py): e_theta = (z, 0, -x)/r, the vessel's sense
        rings.setdefault(round(r, 9), []).append(((u[0] * c[0] + u[2] * c[2]) / r, (u[0] * c[2] - u[2] * c[0]) / r, pk))
    rows = [(r,) + tuple(sum(v[i] for v in ring) / len(ring) for i in range(3)) for r, ring in sorted(rings.items())]
    if not rows or not all(math.isfinite(x) for row in rows for x in row):
        # a NaN would slip through every max() and <= below: fail on it here
        sys.exit(f"{case}/{time}: no cells, or a non-finite velocity or pressure")
    return rows


def compare(rows, swirl, frame, skip_outlet):
    """Worst errors against the analytic flow over the rings from index skip_outlet on: u_r and
    u_theta relative to the largest speed, the pressure rise from the first of these rings
    relative to the whole rise (so that the outlet cells' own error does not count twice)."""
    exact = [analytic(r, swirl, frame) for r, _, _, _ in rows]
    speed = max(max(abs(u) for u, _ in exact), U0 * R / R_F)
    rise = exact[-1][1] - exact[0][1]
    ref, ref_exact = rows[skip_outlet][3], exact[skip_outlet][1]
    worst_u = worst_p = 0.0
    for (r, u_r, u_theta, pk), (exact_u, exact_p) in list(zip(rows, exact))[skip_outlet:]:
        worst_u = max(worst_u, abs(u_theta - exact_u) / speed, abs(u_r + U0 * R / r) / speed)
        worst_p = max(worst_p, abs((pk - ref) - (exact_p - ref_exact)) / rise)
    return worst_u, worst_p


def check(case, time, a):
    rows = profile(case, time)
    print(f"frame {a.frame}, swirl {a.swirl}, {'inviscid' if a.inviscid else 'viscous'}, {a.nr} x {a.ntheta} cells, "
          f"t = {time} s:")
    print("   r [mm]  u_r      exact    u_theta  exact    p        exact")
    for r, u_r, u_theta, pk in rows[::3]:
        exact_u, exact_p = analytic(r, a.swirl, a.frame)
        print(f"   {1e3 * r:6.2f} {u_r:8.3f} {-U0 * R / r:8.3f} {u_theta:8.3f} {exact_u:8.3f} {pk:8.2f} {exact_p:8.2f}")
    all_u, all_p = compare(rows, a.swirl, a.frame, 0)
    worst_u, worst_p = compare(rows, a.swirl, a.frame, a.skip_outlet)
    print(f"all cells: worst velocity error {100 * all_u:.3f} %, pressure {100 * all_p:.3f} %; without the "
          f"{a.skip_outlet} rings at the outlet (zeroGradient U there): velocity {100 * worst_u:.3f} %, pressure "
          f"{100 * worst_p:.3f} % (tolerance {100 * a.tolerance:g} %)")
    failed = worst_u > a.tolerance or worst_p > a.tolerance
    if a.compare_frames:
        other = "lab" if a.frame == "rotating" else "rotating"
        twin = os.path.join(os.path.dirname(case), "twin")
        shutil.rmtree(twin, ignore_errors=True)
        shutil.copytree(case, twin, ignore=shutil.ignore_patterns("[0-9]*.[0-9]*", "log.*"))
        props = os.path.join(twin, "constant", "couplingProperties")
        text = open(props).read()
        gas_omega = OMEGA if other == "rotating" else 0.0
        open(props, "w").write(re.sub(r"frame \{ omega \(0 [^ ]+ 0\)", f"frame {{ omega (0 {gas_omega!r} 0)", text))
        env = dict(os.environ, WM_PROJECT_DIR=a.project_dir)
        run([os.path.abspath(a.solver), "-case", twin], env, os.path.join(twin, "log.cfdDemFoam"))
        run([a.postprocess, "-case", twin, "-func", "writeCellCentres", "-latestTime"], env,
            os.path.join(twin, "log.writeCellCentres"))
        lab, rot = (rows, profile(twin, time)) if a.frame == "lab" else (profile(twin, time), rows)
        speed = U0 * R / R_F
        gap_u = max(abs(l[2] - (q[2] + OMEGA * q[0])) / speed for l, q in zip(lab, rot))
        gap_r = max(abs(l[1] - q[1]) / speed for l, q in zip(lab, rot))
        gap_p = max(abs(l[3] - q[3]) for l, q in zip(lab, rot)) / abs(lab[-1][3])
        print(f"rotating frame vs lab frame on the same mesh: u_theta(lab) {100 * gap_u:.4f} %, u_r {100 * gap_r:.4f} %, "
              f"p {100 * gap_p:.4f} % (tolerance {100 * a.frame_tolerance:g} %)")
        failed = failed or max(gap_u, gap_r, gap_p) > a.frame_tolerance
    if failed:
        sys.exit("the gas does not follow the analytic annulus flow")


if __name__ == "__main__":
    main()
