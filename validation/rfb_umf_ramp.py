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
                             [--seeds 3] [--np N] [--filter-wall lab|lab-mesh|frame] [--restart FILE]

A ramp is one run of a chaotic bed, and the beds spun up from other initial velocities pack
differently: one ramp gives u_mf to about 4 % (10 G, three beds, docs/design.md#u_mf). So u_mf(ramp)
is the mean over --seeds beds (default 3): seed 1 the drivers' default bed at --G, seed k a bed
spun up from initial velocities of seed k (cases/rfb-dem/Allrun --seed k, made when missing), each
ramped into RUN/seed<k>/ (a complete ramp with the same options is reused, so an interrupted
measurement continues); RUN/umf_ramp.{json,txt,png} hold the mean, the seeds' values, their sample
standard deviation and the standard error of the mean. --seeds 1 ramps the one bed (the default,
or --restart's) into RUN itself.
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
from rfbcoating.results import save_figure  # noqa: E402
from rfbcoating.bed import analyse_bed  # noqa: E402
from rfbcoating.runs import read_coupled_case, reduced_bed_folder, run_version, spun_up_bed  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
SEEDS = 3  # beds a u_mf(ramp) is the mean over (cases/common/run_rfb_coupled.sh --umf-seeds)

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
    p.add_argument("--seeds", type=int, default=SEEDS, help="beds to ramp, seeds 1..N; u_mf(ramp) is their mean")
    p.add_argument("--restart", help="with --seeds 1: the spun-up bed to ramp (the driver's --restart; default "
                   "the driver's bed at --G)")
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
    if a.seeds < 1:
        sys.exit(f"rfb_umf_ramp.py: --seeds must be >= 1, got {a.seeds}")
    if a.restart and a.seeds != 1:
        sys.exit("rfb_umf_ramp.py: --restart names one bed: give --seeds 1 with it")
    run = os.path.abspath(a.run_dir)
    if a.seeds == 1:
        result = ramp(run, a, os.path.abspath(a.restart) if a.restart else None, False)
        check(a, result["umf_ramp"], result["umf_annulus"], result["plateau_over_weight"])
        return
    # A measurement whose mean is missing was interrupted: its complete ramps are kept. Once the mean
    # is written, measuring again ramps every bed again: the beds' old results go first, so that a
    # measurement stopped half-way leaves no mix of two for a later call (the old mean stays, for a
    # driver that reads it meanwhile, until the new one replaces it whole).
    interrupted = not os.path.exists(os.path.join(run, "umf_ramp.json"))
    if not interrupted and not a.reuse:
        for seed in range(1, a.seeds + 1):
            old = os.path.join(run, f"seed{seed}", "umf_ramp.json")
            if os.path.exists(old):
                os.remove(old)
    results = []
    for seed in range(1, a.seeds + 1):
        print(f"rfb_umf_ramp.py: bed of seed {seed} of {a.seeds}", flush=True)
        results.append(ramp(os.path.join(run, f"seed{seed}"), a, None if seed == 1 else seed_bed(seed, a),
                            interrupted))
    combine(run, a, results)


def seed_bed(seed, a):
    """The restart of the bed of `seed` at --G: spun up when missing, except with --reuse (which
    analyses what is there and starts no simulation)."""
    if not a.reuse:
        return spun_up_bed(seed, a.G)
    restart = os.path.join(reduced_bed_folder(a.G, seed, False), "bed_spunup.restart")
    if not os.path.exists(restart):
        sys.exit(f"rfb_umf_ramp.py: --reuse: the bed of seed {seed} is missing ({restart}); run without --reuse")
    return restart


def ramp(run, a, restart, keep_complete):
    """One ramp of the bed `restart` (None: the driver's default bed) into `run`, analysed; with
    keep_complete a complete ramp there with the same options is analysed again instead of run again."""
    if a.reuse and not os.path.exists(os.path.join(run, "postProcessing", "pressureDrop.dat")):
        sys.exit(f"rfb_umf_ramp.py: --reuse: no ramp in {run} (postProcessing/pressureDrop.dat); run without --reuse")
    if not a.reuse and not (keep_complete and same_ramp(run, a, restart)):
        # the ramp's result goes before the run writes over its data: a run that stops leaves no
        # umf_ramp.json beside half of a ramp for a later call to take as complete
        if os.path.exists(os.path.join(run, "umf_ramp.json")):
            os.remove(os.path.join(run, "umf_ramp.json"))
        # --umf wenyu: the ramp's end is scaled by Wen & Yu's u_mf (the default, ramp, is what this measures)
        command = [os.path.join(ROOT, "cases", "rfb-reduced", "Allrun"), "--G", "%g" % a.G, "--umf", "wenyu",
                   "--umf-multiple", repr(a.multiple), "--coat-start", "0", "--ramp", repr(a.ramp), "--end", repr(a.ramp), "--filter", repr(a.filter),
                   "--voidage", a.voidage, "--voidage-smoothing", repr(a.voidage_smoothing), "--swirl", a.swirl, "--model", a.model, "--fluid-velocity", a.fluid_velocity, "--steps", str(a.steps),
                   "--filter-wall", a.filter_wall, "--np", str(a.np), "--run-dir", run] + (["--inviscid"] if a.inviscid else []) + \
            (["--restart", restart] if restart else [])
        print("rfb_umf_ramp.py: " + " ".join(command), flush=True)
        if subprocess.run(command).returncode != 0:
            sys.exit("rfb_umf_ramp.py: the coupled run failed")
    return analyse(run, a, restart)


def ramp_options(a, restart):
    """What a ramp's result depends on, recorded in its umf_ramp.json (reuse only when all match)."""
    return {"G": a.G, "multiple": a.multiple, "ramp_s": a.ramp, "filter": a.filter, "voidage_method": a.voidage,
            "voidage_smoothing": a.voidage_smoothing, "swirl": a.swirl, "model": a.model,
            "fluid_velocity": a.fluid_velocity, "viscous": not a.inviscid, "steps": a.steps,
            "filter_wall": a.filter_wall, "np": a.np, "restart": restart,
            # a ramp of another solver version is made again (the drivers' stamp: the divided
            # voidage has a version of its own)
            "run_version": run_version(["--voidage", a.voidage])}


def same_ramp(run, a, restart):
    try:
        done = json.load(open(os.path.join(run, "umf_ramp.json")))
    except (OSError, ValueError):
        return False
    return (isinstance(done.get("umf_ramp"), (int, float)) and math.isfinite(done["umf_ramp"])
            and all(done.get(k) == v for k, v in ramp_options(a, restart).items()))


def check(a, umf, annulus, plateau_over_weight):
    """--check: u_mf(ramp) within --tolerance of the packed annulus' u_mf, the plateau within 15 % of
    the bed's weight; exits 1 with the failures."""
    if not a.check:
        return
    failures = []
    if not abs(umf / annulus - 1) <= a.tolerance:
        failures.append(f"u_mf(ramp) {umf:.4f} m/s is {100 * (umf / annulus - 1):+.1f} % off the packed "
                        f"annulus' {annulus:.4f} m/s (tolerance {100 * a.tolerance:g} %)")
    if not abs(plateau_over_weight - 1) <= 0.15:
        failures.append(f"plateau {plateau_over_weight:.3f} x the weight is not within 15 % of it")
    if failures:
        sys.exit("\n".join(failures))
    print("check passed")


def combine(run, a, results):
    """RUN/umf_ramp.{json,txt,png}: the mean over the seeds' ramps, their spread and standard error."""
    n = len(results)
    values = [r["umf_ramp"] for r in results]
    for seed, v in enumerate(values, 1):
        if not math.isfinite(v):  # a mean of it would be cached and stop every driver run after
            sys.exit(f"rfb_umf_ramp.py: the ramp of the bed of seed {seed} gave no u_mf ({v}): see "
                     f"{os.path.join(run, 'seed%d' % seed, 'umf_ramp.txt')}; no mean written")
    mean = sum(values) / n
    std = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    sem = std / math.sqrt(n)

    def average(key):
        return sum(r[key] for r in results) / n

    result = {k: v for k, v in results[0].items() if k not in ("curve", "restart")}
    result.update({"umf_ramp": mean, "umf_ramp_seeds": values, "umf_ramp_std": std, "umf_ramp_sem": sem,
                   "seeds": n, "umf_annulus": average("umf_annulus"), "umf_surface": average("umf_surface"),
                   "packed_branch_over_ergun": average("packed_branch_over_ergun"),
                   "plateau_pa": average("plateau_pa"), "weight_pa": average("weight_pa"),
                   "plateau_over_weight": average("plateau_over_weight"),
                   "bed_inner_radius": average("bed_inner_radius"), "bed_voidage": average("bed_voidage")})
    lines = [f"u_mf(ramp) at {a.G:g} G = {mean:.4f} m/s, the mean over the beds of seeds 1-{n}; sample standard "
             f"deviation {std:.4f} m/s ({100 * std / mean:.1f} %), standard error of the mean {sem:.4f} m/s "
             f"({100 * sem / mean:.1f} %)"]
    for seed, r in enumerate(results, 1):
        lines.append(f"  seed {seed}: u_mf(ramp) {r['umf_ramp']:.4f} m/s, packed branch {r['packed_branch_over_ergun']:.3f} x Ergun, "
                     f"plateau {r['plateau_over_weight']:.3f} x weight, bed r_i {r['bed_inner_radius']:.5f} m, voidage "
                     f"{r['bed_voidage']:.3f} (seed{seed}/umf_ramp.txt)")
    lines.append(f"packed annulus (Ergun meets the weight, mean over the beds) {result['umf_annulus']:.4f} m/s; "
                 f"Wen & Yu at omega^2 R {result['umf_wenyu']:.4f} m/s")
    text = "\n".join(lines)
    print(text)
    os.makedirs(run, exist_ok=True)
    with open(os.path.join(run, "umf_ramp.txt.tmp"), "w") as f:
        f.write(text + "\n")
    os.replace(os.path.join(run, "umf_ramp.txt.tmp"), os.path.join(run, "umf_ramp.txt"))

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for seed, r in enumerate(results, 1):
        u, bed_dp = r["curve"]
        ax.plot(u, bed_dp, lw=0.9, color=f"C{seed - 1}", label=f"seed {seed}: u_mf {r['umf_ramp']:.2f} m/s")
        ax.axvline(r["umf_ramp"], color=f"C{seed - 1}", lw=0.7, ls=":")
    ax.axvline(mean, color="k", ls="-.", label=f"mean u_mf(ramp) {mean:.2f} +- {sem:.2f} m/s (standard error)")
    ax.axhline(result["weight_pa"], color="k", ls="--", lw=0.8, label=f"fully fluidized {result['weight_pa']:.0f} Pa")
    save_plot(fig, ax, result["weight_pa"], f"RFB {a.G:g} G, reduced slice: pressure-drop ramps of {n} beds",
              os.path.join(run, "umf_ramp.png"))
    # the drivers read umf_ramp.json: written last, whole, then renamed
    with open(os.path.join(run, "umf_ramp.json.tmp"), "w") as f:
        json.dump(result, f, indent=1)
    os.replace(os.path.join(run, "umf_ramp.json.tmp"), os.path.join(run, "umf_ramp.json"))
    print(f"wrote {run}/umf_ramp.json, .txt and .png")
    check(a, mean, result["umf_annulus"], result["plateau_over_weight"])


def first_dump(run):
    folder = os.path.join(run, "VTK-particles")
    if not os.path.isdir(folder):
        sys.exit(f"rfb_umf_ramp.py: {folder}: missing (no particle dumps of the ramp)")
    dumps = [f for f in os.listdir(folder) if f.startswith("particles_") and f.endswith(".txt") and "final" not in f]
    if not dumps:
        sys.exit(f"{folder}: no particle dumps")
    return os.path.join(folder, min(dumps, key=lambda f: int(f.split("_")[1].split(".")[0])))


def analyse(run, a, restart=None):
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
    if not t or t[-1] < 0.999 * a.ramp:  # a ramp stopped part-way has no plateau to read (--reuse)
        sys.exit(f"rfb_umf_ramp.py: the ramp in {run} ends at t = {t[-1] if t else 0:g} s, before --ramp {a.ramp:g} s: "
                 "it did not finish; run it again")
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
    with open(os.path.join(run, "umf_ramp.txt.tmp"), "w") as f:
        f.write(text + "\n")
    os.replace(os.path.join(run, "umf_ramp.txt.tmp"), os.path.join(run, "umf_ramp.txt"))
    result = ramp_options(a, restart)
    if a.reuse:
        # a ramp analysed again keeps the version it was made with (unknown when it has no record):
        # the current one is not stamped onto an older ramp
        try:
            result["run_version"] = json.load(open(os.path.join(run, "umf_ramp.json")))["run_version"]
        except (OSError, ValueError, KeyError):
            result["run_version"] = "unknown"
    result.update({"umf_ramp": reached, "umf_wenyu": umf_wy,
                   "umf_annulus": u_packed, "umf_surface": u_surface, "packed_branch_over_ergun": scale,
                   "plateau_pa": plateau, "weight_pa": weight, "plateau_over_weight": plateau / weight,
                   "bed_inner_radius": r_i, "bed_voidage": eps, "ramp_end_u0": u_end})

    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(u, bed_dp, label=f"cfdDemFoam, bed (inlet - outlet - freeboard), {a.smooth * 1e3:.0f} ms average")
    grid = [u_end * k / 200 for k in range(201)]
    ax.plot(grid, [ergun(g) for g in grid], "k:", label=f"packed bed, Ergun over the annulus (eps {eps:.2f})")
    ax.axhline(weight, color="k", ls="--", label=f"fully fluidized {weight:.0f} Pa")
    ax.axvline(umf_wy, color="C1", ls="-.", label=f"u_mf Wen & Yu {umf_wy:.2f} m/s")
    ax.axvline(reached, color="C2", ls="-.", label=f"u_mf ramp {reached:.2f} m/s")
    ax.plot(grid, [scale * ergun(g) for g in grid], color="C2", lw=0.8, ls=":", label=f"{scale:.2f} x Ergun (packed branch fit)")
    ax.axhline(plateau, color="C2", lw=0.8, ls="--", label=f"plateau {plateau:.0f} Pa")
    save_plot(fig, ax, weight, f"RFB {a.G:g} G, reduced slice: pressure-drop ramp", os.path.join(run, "umf_ramp.png"))
    print(f"wrote {run}/umf_ramp.png and umf_ramp.txt")
    if not math.isfinite(reached):  # no json: a cached NaN would stop every driver run after it
        sys.exit(f"rfb_umf_ramp.py: the ramp in {run} gave no u_mf ({reached}): see {run}/umf_ramp.png; no umf_ramp.json written")
    # machine-readable, for the case drivers' --umf ramp: written last, whole, then renamed
    with open(os.path.join(run, "umf_ramp.json.tmp"), "w") as f:
        json.dump(result, f, indent=1)
    os.replace(os.path.join(run, "umf_ramp.json.tmp"), os.path.join(run, "umf_ramp.json"))
    return dict(result, curve=(u, bed_dp))


def save_plot(fig, ax, weight, title, path):
    """A ramp's figure: drop against u0 up to 2.5 weights, written whole (a temporary, then renamed)."""
    ax.set_ylim(0, 2.5 * weight)
    ax.set_xlabel("u0 at the distributor (m/s)")
    ax.set_ylabel("bed pressure drop (Pa)")
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path, dpi=120)
    plt.close(fig)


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
