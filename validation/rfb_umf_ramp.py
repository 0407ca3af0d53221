#!/usr/bin/python3
"""Minimum fluidization velocity of the RFB measured from a simulated pressure-drop ramp.

Runs the reduced coupled case (cases/rfb-reduced) with the distributor velocity growing
linearly from 0 to --multiple x u_mf(Wen & Yu) over --ramp seconds, and plots the bed pressure
drop against the superficial velocity at the distributor u0(t):
  - bed pressure drop = inlet - outlet minus the gas-only drop of the freeboard (Bernoulli from
    the bed surface r_i to the filter r_f, with the gas leaving the bed co-rotating and a free
    vortex inside: rho/2 [u0^2 R^2 (1/r_f^2 - 1/r_i^2) + omega^2 r_i^2 (r_i^2/r_f^2 - 1)]);
  - the packed bed: Ergun integrated over the annulus with u(r) = u0 R / r
      dP = 150 mu (1-e)^2/(e^3 d^2) u0 R ln(R/r_i) + 1.75 rho (1-e)/(e^3 d) u0^2 R^2 (1/r_i - 1/R);
  - the fully fluidized bed: its weight in the centrifugal field (1-e)(rho_p-rho_f) w^2 (R^2-r_i^2)/2.
u_mf(ramp) is where the packed branch of the simulated drop (fitted as a multiple of Ergun
over u0 <= 0.5 u_mf) meets its fluidized plateau (the mean over the last 20 % of the ramp):
the classic reading of a fluidization curve; u_mf(surface) where the packed bed's local
Ergun gradient at r_i equals the local weight (the surface starts to move: an RFB fluidizes
from its free surface outward). Reported next to u_mf(Wen & Yu, omega^2 R) of build/bin/rfb-umf.
Without --check a study: it asserts nothing (exit 0 whatever it measures; non-zero only when the
run fails or the ramp cannot be read); --check asserts u_mf(ramp) and the plateau.

  validation/rfb_umf_ramp.py [--G 10] [--multiple 1.5] [--ramp 1.0] [--run-dir DIR] [--reuse]
                             [--np N] [--filter-wall lab|lab-mesh|frame]

A ramp is one run of a chaotic bed: two rank counts (--np) differ in the last bits and so in
their u_mf, by 2.1 % at 40 G (docs/design.md#u_mf).
"""
import argparse
import json
import math
import os
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from rfbcoating import params as paper_params  # noqa: E402
from rfbcoating.bed import analyse_bed  # noqa: E402
from rfbcoating.runs import read_coupled_case  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))

RHO_F, MU = 1.205, 1.8e-5  # air (paper Table 2), as in cases/common/rfb_cfd/constant/transportProperties


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--G", type=float, default=10)
    p.add_argument("--multiple", type=float, default=1.5, help="u0 at the end of the ramp, in u_mf(Wen & Yu)")
    p.add_argument("--ramp", type=float, default=1.0, help="ramp duration = simulated time, s")
    p.add_argument("--filter", type=float, default=0.02)
    p.add_argument("--voidage", choices=["centre", "divided"], default="centre", help="voidage method of the run")
    p.add_argument("--voidage-smoothing", type=float, default=0.0, help="voidage smoothing length of the run, m (0: none)")
    p.add_argument("--swirl", choices=["slip", "none", "vessel"], default="slip", help="the distributor's tangential gas velocity")
    p.add_argument("--model", choices=["A", "B"], default="A", help="gas model of the run")
    p.add_argument("--fluid-velocity", choices=["cell", "interpolated"], default="cell",
                   help="gas velocity at the particle of the run")
    p.add_argument("--inviscid", action="store_true", help="the paper's inviscid gas")
    p.add_argument("--steps", type=int, default=10, help="DEM steps per CFD step")
    p.add_argument("--filter-wall", choices=["lab", "lab-mesh", "frame"], default="lab",
                   help="the bag filter's wall for the particles (the driver's option; default lab)")
    p.add_argument("--np", type=int, default=1, help="MPI ranks of the run (another rank count: last-bit differences, "
                   "so two rank counts show the ramp's chaotic spread)")
    p.add_argument("--smooth", type=float, default=0.02, help="moving-average window of the pressure drop, s")
    p.add_argument("--run-dir", default=os.path.join(ROOT, "validation", "run", "rfb_umf_ramp"))
    p.add_argument("--reuse", action="store_true", help="analyse an existing run in --run-dir")
    p.add_argument("--check", action="store_true",
                   help="exit 1 unless u_mf(ramp) is within --tolerance of the packed annulus' u_mf and the "
                        "plateau within 15 %% of the bed's weight")
    p.add_argument("--tolerance", type=float, default=0.05)
    a = p.parse_args()
    if a.ramp <= 0 or a.multiple <= 0:
        sys.exit("rfb_umf_ramp.py: --ramp and --multiple must be > 0")
    run = os.path.abspath(a.run_dir)
    if not a.reuse:
        # --umf wenyu: the ramp's end is scaled by Wen & Yu's u_mf (the default, ramp, is what this measures)
        command = [os.path.join(ROOT, "cases", "rfb-reduced", "Allrun"), "--G", "%g" % a.G, "--umf", "wenyu",
                   "--umf-multiple", repr(a.multiple), "--coat-start", "0", "--ramp", repr(a.ramp), "--end", repr(a.ramp), "--filter", repr(a.filter),
                   "--voidage", a.voidage, "--voidage-smoothing", repr(a.voidage_smoothing), "--swirl", a.swirl, "--model", a.model, "--fluid-velocity", a.fluid_velocity, "--steps", str(a.steps),
                   "--filter-wall", a.filter_wall, "--np", str(a.np), "--run-dir", run] + (["--inviscid"] if a.inviscid else [])
        print("rfb_umf_ramp.py: " + " ".join(command), flush=True)
        if subprocess.run(command).returncode != 0:
            sys.exit("rfb_umf_ramp.py: the coupled run failed")
    analyse(run, a)


def first_dump(run):
    folder = os.path.join(run, "VTK-particles")
    dumps = [f for f in os.listdir(folder) if f.startswith("particles_") and f.endswith(".txt") and "final" not in f]
    if not dumps:
        sys.exit(f"{folder}: no particle dumps")
    return os.path.join(folder, min(dumps, key=lambda f: int(f.split("_")[1].split(".")[0])))


def analyse(run, a):
    v = paper_params.read()
    R, d, rho_p = v["R"], v["d"], v["rho"]
    case = read_coupled_case(run)
    u_end, omega, depth, r_f = (case[k] for k in ("superficialVelocity", "vesselOmega", "depth", "filterRadius"))
    bed = analyse_bed(first_dump(run), depth, R, 0.001)
    r_i, eps = bed["r_in"], 1.0 - bed["plateau"]
    umf_wy = u_end / a.multiple
    weight = (1 - eps) * (rho_p - RHO_F) * omega ** 2 * (R ** 2 - r_i ** 2) / 2
    A = 150 * MU * (1 - eps) ** 2 / (eps ** 3 * d ** 2)
    B = 1.75 * RHO_F * (1 - eps) / (eps ** 3 * d)
    ergun = lambda u: A * u * R * math.log(R / r_i) + B * u * u * R * R * (1 / r_i - 1 / R)
    freeboard = lambda u: 0.5 * RHO_F * (u * u * R * R * (1 / r_f ** 2 - 1 / r_i ** 2)
                                         + omega ** 2 * r_i ** 2 * (r_i ** 2 / r_f ** 2 - 1))
    # surface: local Ergun gradient at r_i with u = u0 R / r_i equals the local weight per volume
    surface_weight = (1 - eps) * (rho_p - RHO_F) * omega ** 2 * r_i
    u_surface = solve(lambda u: A * u * R / r_i + B * (u * R / r_i) ** 2 - surface_weight, 1e-6, 100)
    u_packed = solve(lambda u: ergun(u) - weight, 1e-6, 100)

    rows = [l.split() for l in open(os.path.join(run, "postProcessing", "pressureDrop.dat")) if not l.startswith("#")]
    t = [float(r[0]) for r in rows]
    total = [float(r[1]) for r in rows]
    u = [u_end * min(ti / a.ramp, 1.0) for ti in t]
    window = max(1, int(round(a.smooth / (t[1] - t[0])))) if len(t) > 1 else 1
    smooth = moving_average(total, window)
    bed_dp = [s - freeboard(ui) for s, ui in zip(smooth, u)]
    # The classic reading: the packed branch (the simulated drop over u0 <= 0.5 u_mf, fitted as
    # s x Ergun) meets the fluidized plateau (the mean drop over the last 20 % of the ramp).
    packed = [(b, ergun(ui)) for ui, b in zip(u, bed_dp) if 0 < ui <= 0.5 * umf_wy]
    top = [b for ui, b in zip(u, bed_dp) if ui >= 0.8 * u_end]
    if not packed or not top:
        sys.exit("rfb_umf_ramp.py: the ramp has no packed branch or no plateau to read")
    scale = sum(b * e for b, e in packed) / sum(e * e for _, e in packed)
    plateau = sum(top) / len(top)
    reached = solve(lambda x: scale * ergun(x) - plateau, 1e-6, 100)
    peak = max(bed_dp)
    lines = [
        f"bed: r_i {r_i:.5f} m, voidage {eps:.3f}; fully fluidized {weight:.1f} Pa; filter {r_f} m",
        f"u_mf(Wen & Yu, omega^2 R) {umf_wy:.4f} m/s; packed Ergun meets the weight at {u_packed:.4f} m/s "
        f"({u_packed / umf_wy:.3f} u_mf); the surface starts to move at {u_surface:.4f} m/s ({u_surface / umf_wy:.3f} u_mf)",
        f"simulated ramp 0 -> {u_end:.4f} m/s over {a.ramp} s: packed branch {scale:.3f} x Ergun, plateau "
        f"{plateau:.1f} Pa ({plateau / weight:.3f} x weight), peak {peak:.1f} Pa ({peak / weight:.3f} x weight)",
        f"u_mf(ramp) = {reached:.4f} m/s = {reached / umf_wy:.3f} u_mf(Wen & Yu) (packed branch meets the plateau)",
    ]
    for speed in (0.25, 0.5, 0.75):
        k = min(range(len(u)), key=lambda i: abs(u[i] - speed * umf_wy))
        lines.append(f"  at u0 = {speed:.2f} u_mf: bed drop {bed_dp[k]:.1f} Pa, packed Ergun {ergun(u[k]):.1f} Pa "
                     f"(ratio {bed_dp[k] / ergun(u[k]):.3f})")
    text = "\n".join(lines)
    print(text)
    open(os.path.join(run, "umf_ramp.txt"), "w").write(text + "\n")
    # machine-readable, for the case drivers' --umf ramp (written whole, then renamed)
    result = {"G": a.G, "voidage_method": a.voidage, "voidage_smoothing": a.voidage_smoothing, "swirl": a.swirl, "model": a.model, "fluid_velocity": a.fluid_velocity,
              "viscous": not a.inviscid, "steps": a.steps, "filter": r_f, "umf_ramp": reached, "umf_wenyu": umf_wy,
              "umf_annulus": u_packed, "umf_surface": u_surface, "packed_branch_over_ergun": scale,
              "plateau_pa": plateau, "weight_pa": weight, "plateau_over_weight": plateau / weight,
              "bed_inner_radius": r_i, "bed_voidage": eps, "ramp_s": a.ramp, "ramp_end_u0": u_end}
    with open(os.path.join(run, "umf_ramp.json.tmp"), "w") as f:
        json.dump(result, f, indent=1)
    os.replace(os.path.join(run, "umf_ramp.json.tmp"), os.path.join(run, "umf_ramp.json"))

    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(u, bed_dp, label=f"cfdDemFoam, bed (inlet - outlet - freeboard), {a.smooth * 1e3:.0f} ms average")
    grid = [u_end * k / 200 for k in range(201)]
    ax.plot(grid, [ergun(g) for g in grid], "k:", label=f"packed bed, Ergun over the annulus (eps {eps:.2f})")
    ax.axhline(weight, color="k", ls="--", label=f"fully fluidized {weight:.0f} Pa")
    ax.axvline(umf_wy, color="C1", ls="-.", label=f"u_mf Wen & Yu {umf_wy:.2f} m/s")
    ax.axvline(reached, color="C2", ls="-.", label=f"u_mf ramp {reached:.2f} m/s")
    ax.plot(grid, [scale * ergun(g) for g in grid], color="C2", lw=0.8, ls=":", label=f"{scale:.2f} x Ergun (packed branch fit)")
    ax.axhline(plateau, color="C2", lw=0.8, ls="--", label=f"plateau {plateau:.0f} Pa")
    ax.set_ylim(0, 2.5 * weight)
    ax.set_xlabel("u0 at the distributor (m/s)")
    ax.set_ylabel("bed pressure drop (Pa)")
    ax.set_title(f"RFB {a.G:g} G, reduced slice: pressure-drop ramp")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(run, "umf_ramp.png"), dpi=120)
    print(f"wrote {run}/umf_ramp.png and umf_ramp.txt")
    if a.check:
        failures = []
        if not abs(reached / u_packed - 1) <= a.tolerance:
            failures.append(f"u_mf(ramp) {reached:.4f} m/s is {100 * (reached / u_packed - 1):+.1f} % off the packed "
                            f"annulus' {u_packed:.4f} m/s (tolerance {100 * a.tolerance:g} %)")
        if not abs(plateau / weight - 1) <= 0.15:
            failures.append(f"plateau {plateau:.1f} Pa is not within 15 % of the weight {weight:.1f} Pa")
        if failures:
            sys.exit("\n".join(failures))
        print("check passed")


def moving_average(values, window):
    """Centred moving average (a trailing one would lag the ramp by half the window)."""
    prefix = [0.0]
    for value in values:
        prefix.append(prefix[-1] + value)
    half = window // 2
    out = []
    for k in range(len(values)):
        lo, hi = max(0, k - half), min(len(values), k + half + 1)
        out.append((prefix[hi] - prefix[lo]) / (hi - lo))
    return out


def solve(f, lo, hi):
    """Root of an increasing f on [lo, hi] by bisection."""
    if f(lo) > 0 or f(hi) < 0:
        return float("nan")
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


if __name__ == "__main__":
    main()
