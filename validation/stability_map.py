#!/usr/bin/python3
"""Where the coupled model stays stable: short coupled runs of the reduced RFB (cases/rfb-reduced)
over pairs of knobs, each run classified

  stable      finished; largest overlap <= 10 % of d, the restitution of a binary collision at its
              DEM step and spring within 0.05 of the paper's 0.9 (for every phase of the first
              contact within a step: PHASES of them, their mean reported too), solid volume and exchanged
              momentum balanced (<= 1e-9), no particle lost or outside the mesh;
  inaccurate  finished, but one of these is off (the table says which);
  failed      stopped: the reason and the check that caught it (non-finite particle or force,
              floating-point trap, voidage <= 0, lost particles, time-out).

The runs use fix stability/guard in warn mode (--guards warn), so that the map shows what
happens past the guard's limits; the column `guard` says what the default guard (stop mode)
would have done. The boundaries are compared with the textbook limits: dt < T_d/10 (the paper),
velocity Verlet's dt/T_d < 0.225 for a pair and 0.159 for a chain of particles
(coupling/StabilityLimits.h), the gas Courant number 1, and
the particle response time against the coupling interval.

Maps (--maps, comma-separated; default all):
  dt-kn          DEM step / T_d (eq. 17) 0.05-0.4 x spring k_n 500, 5000, 50000 N/m (same e);
                 the CFD step held near the paper's 1.5e-4 s (DEM steps per CFD step adjusted)
  G-u0           G 1.5-100 x u0 / u_mf 0.5-5 (u_mf: the packed-annulus estimate at that G; not
                 1 G, which rfb-umf takes for the conventional bed)
  cells-voidage  radial cell size / d 1-5 (uniform radial cells) x voidage method centre, divided
  steps-u0       DEM steps per CFD step 1-200 x u0 / u_mf 1.8, 3
  fb-dt          the conventional FB (cases/fb-paper --reduced, 1 G, 1.8 u_mf, its settled bed):
                 DEM step / T_d 0.05-0.2, the CFD step held near the paper's
  fb-steps       the FB: DEM steps per CFD step 1-200 at the paper's DEM step

Every run starts from the bed spun up at 10 G (cases/rfb-dem, made when missing) and lasts
--end s (default 0.1, gas ramp 0.02 s). A run whose verdict.json exists is not run again, so an
interrupted map continues where it stopped. Results: validation/results/stability_map/
(stability_map.csv, stability_map.json with the command, commit and date, map_<name>.png).

  validation/stability_map.py [--quick] [--maps dt-kn,G-u0] [--end 0.1] [--jobs 2]

--quick (ctest, label validation): three runs of 0.02 s into validation/run/stability-quick/:
the paper's point must be stable, dt = 0.4 T_d must not be, and the same with the guard in stop
mode must stop with the guard's message."""
import argparse
import concurrent.futures
import csv
import datetime
import json
import math
import os
import re
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from rfbcoating import params, runs  # noqa: E402
from rfbcoating.results import save_figure  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, ".."))
DRIVER = os.path.join(ROOT, "cases", "rfb-reduced", "Allrun")
FB_DRIVER = os.path.join(ROOT, "cases", "fb-paper", "Allrun")
PAPER = params.read()
CFD_STEP = 10 * PAPER["dt"]  # s, the paper's coupling interval (10 DEM steps of 1.5e-5 s)
VERLET_PAIR = 1.0 / (math.pi * math.sqrt(2.0))  # dt/T_d, coupling/StabilityLimits.h (0.225)
OVERLAP_LIMIT, RESTITUTION_LIMIT, BALANCE_LIMIT = 0.1, 0.05, 1e-9
CHAIN = 1.0 / (2 * math.pi)  # dt/T_d, velocity Verlet on a chain of equal particles (0.159)
GUARD_STOP_DT, GUARD_STOP_OVERLAP = CHAIN, 0.2  # fix stability/guard's defaults


def vibration_period(kn):
    return 2 * math.pi * math.sqrt(PAPER["mp"] / kn)  # eq. 17


def dem_point(ratio, kn):
    """DEM step for dt/T_d = ratio at k_n, and the DEM steps per CFD step that keep the CFD step
    nearest the paper's."""
    dt = ratio * vibration_period(kn)
    return dt, max(1, round(CFD_STEP / dt))


def runs_of(name, quick):
    """(run name, x, y, driver options) of one map."""
    paper_ratio = PAPER["dt"] / vibration_period(PAPER["kn"])
    if quick:
        return [(f"dt{r:.4g}-kn5000{'-stop' if stop else ''}", r, 5000.0,
                 ["--dem-dt", repr(dem_point(r, 5000.0)[0]), "--steps", str(dem_point(r, 5000.0)[1])]
                 + (["--guards", "stop"] if stop else []))
                for r, stop in ((paper_ratio, False), (0.4, False), (0.4, True))]
    out = []
    if name == "dt-kn":
        for kn in (500.0, 5000.0, 50000.0):
            for r in (0.05, PAPER["dt"] / vibration_period(PAPER["kn"]), 0.1, 0.125, 0.15, 0.16, 0.175, 0.2, 0.25, 0.3, 0.4):
                dt, steps = dem_point(r, kn)
                out.append((f"dt{r:.4g}-kn{kn:g}", r, kn, ["--dem-dt", repr(dt), "--steps", str(steps), "--kn", repr(kn)]))
    elif name == "G-u0":
        for G in (1.5, 3, 10, 30, 100):  # not 1: rfb-umf reads --G 1 as the conventional bed
            for m in (0.5, 1.0, 1.8, 3.0, 5.0):
                out.append((f"G{G:g}-u{m:g}", G, m, ["--G", str(G), "--umf-multiple", str(m)]))
    elif name == "cells-voidage":
        span = 0.06 - 0.02  # m, filter to vessel wall
        for v in ("centre", "divided"):
            for k in (1, 1.5, 2, 3, 5):
                n = max(1, round(span / (k * PAPER["d"])))
                out.append((f"cell{k:g}d-{v}", span / n / PAPER["d"], v, ["--radial-cells", str(n), "--grading", "1", "--voidage", v]))
    elif name == "fb-dt":
        for r in (0.05, PAPER["dt"] / vibration_period(PAPER["kn"]), 0.1, 0.15, 0.16, 0.175, 0.2):
            dt, steps = dem_point(r, PAPER["kn"])
            out.append((f"dt{r:.4g}", r, PAPER["kn"], ["--dem-dt", repr(dt), "--steps", str(steps)]))
    elif name == "fb-steps":
        for s in (1, 10, 50, 100, 200):
            out.append((f"steps{s}", s, 1.8, ["--steps", str(s)]))
    elif name == "steps-u0":
        for m in (1.8, 3.0):
            for s in (1, 10, 50, 100, 200):
                out.append((f"steps{s}-u{m:g}", s, m, ["--steps", str(s), "--umf-multiple", str(m)]))
    else:
        sys.exit(f"stability_map.py: --maps: unknown map '{name}' (known: dt-kn G-u0 cells-voidage steps-u0 fb-dt fb-steps)")
    return out


PHASES = 5  # first-contact phases (within one step) the restitution is averaged over


def restitution(dt, kn, work):
    """(mean, farthest from e) restitution of a head-on collision of two of the paper's particles at 1 m/s with the cases'
    contact law (cases/common/contact_law.in) at DEM step dt and spring kn (same e by eq. 12),
    averaged over PHASES starting gaps spread over one step of approach: with a contact resolved by
    a few steps, where in a step it begins changes e by up to 0.1 (0.88-1.0 at dt = T_d/10)."""
    values = [collision(dt, kn, work, (k + 0.5) / PHASES * dt * 1.0) for k in range(PHASES)]
    if not all(math.isfinite(v) for v in values):
        return float("nan"), float("nan")
    return sum(values) / len(values), max(values, key=lambda v: abs(v - PAPER["e"]))


def collision(dt, kn, work, gap):
    """One head-on collision from a gap (m) between the surfaces; the restitution."""
    common = os.path.join(ROOT, "cases", "common")
    script = os.path.join(work, "in.collision")
    steps = int(math.ceil(3 * vibration_period(kn) / dt)) + 10
    with open(script, "w") as f:
        f.write(f"""atom_style granular
atom_modify map array sort 0 0
newton off
communicate single vel yes
units si
region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 3 box
neighbor 0.0005 bin
variable knOverride index {kn!r}
include {common}/paper_dem.in
include {common}/contact_law.in
timestep {dt!r}
create_atoms 1 single {-0.001 - 0.5 * gap!r} 0 0 units box
create_atoms 1 single {0.001 + 0.5 * gap!r} 0 0 units box
set atom * diameter 0.002 density 1373
set atom 1 vx 0.5
set atom 2 vx -0.5
fix integrate all nve/sphere
run {steps}
variable relative equal vx[2]-vx[1]
print "relative velocity after: ${{relative}}"
""")
    binary = os.path.join(runs.build_bin(), "liggghts-rfb")
    r = subprocess.run([binary, "-in", script, "-log", "none", "-echo", "none"], cwd=work,
                       capture_output=True, text=True, timeout=120)
    m = re.search(r"relative velocity after: (\S+)", r.stdout)
    if r.returncode != 0 or not m:
        return float("nan")
    value = float(m.group(1))  # separating speed after a closing speed of 1 m/s: e itself
    return value if math.isfinite(value) else float("nan")


def floats(pattern, text):
    return [float(v) for v in re.findall(pattern, text) if re.match(r"^[-+0-9.eE]+$", v)]


def classify(folder, status, timed_out, dt, kn):
    """The verdict of one finished (or stopped) run from its logs."""
    read = lambda name: open(os.path.join(folder, name), errors="replace").read() if os.path.exists(os.path.join(folder, name)) else ""
    foam, dem, driver = read("log.cfdDemFoam"), read("log.liggghts"), read("run.log")
    progress = [l for l in foam.splitlines() if l.startswith("progress:")]
    text = "\n".join(progress)
    courant = max(floats(r"gas Courant number ([^,\s]+)", text), default=float("nan"))
    volume = max(floats(r"solid volume error ([^,\s]+)", text), default=float("nan"))
    imbalance = max(floats(r"exchange imbalance ([^,\s]+)", text), default=float("nan"))
    outside = max(floats(r"outside mesh ([0-9]+)", text), default=0)
    # thermo rows under a header that ends in guard[4] (the largest overlap; the RFB and FB scripts)
    header = next((l.split() for l in dem.splitlines() if l.split()[:2] == ["Step", "Time"] and l.split()[-1] == "guard[4]"), [])
    thermo = [l.split() for l in dem.splitlines() if re.match(r"^\s*\d+\s+[-0-9.eE+]+\s+\d+\s", l)]
    thermo = [r for r in thermo if header and len(r) == len(header)]
    overlaps = [float(r[-1]) for r in thermo if re.match(r"^[-+0-9.eE]+$", r[-1])]
    overlap = max(overlaps, default=float("nan"))
    warned = re.search(r"Fix stability/guard: particles .*? overlap by ([0-9.eE+-]+)", dem)
    if warned:
        overlap = max(overlap, float(warned.group(1))) if math.isfinite(overlap) else float(warned.group(1))
    atoms = [int(r[2]) for r in thermo]
    lost = (atoms[0] - min(atoms)) if atoms else 0
    e, e_worst = restitution(dt, kn, folder)
    reason = ""
    if timed_out:
        verdict, reason = "failed", "time-out"
    elif status != 0:
        verdict = "failed"
        # the stopping message: an ERROR or FATAL line and what follows it, not the warnings before
        both = "\n".join(l for l in (foam + "\n" + dem + "\n" + driver).splitlines()
                         if "WARNING" not in l and "Warning" not in l)
        for key, name in (("Fix stability/guard: the DEM time step", "stability guard: time step"),
                          ("Fix stability/guard: particles", "stability guard: overlap"),
                          ("floating-point exception", "floating-point trap"),
                          ("not finite", "non-finite particle or force check"),
                          ("voidage <= 0", "voidage guard (<= 0)"),
                          ("particles were lost", "lost-particle check"),
                          ("Lost atoms", "lost particles (LIGGGHTS)")):
            if key in both:
                reason = name
                break
        if not reason:
            first = next((l.strip() for l in both.splitlines() if "ERROR" in l or "FATAL" in l or "error:" in l), "")
            reason = "other: " + first[:120]
    else:
        problems = []
        if not (overlap <= OVERLAP_LIMIT):
            problems.append(f"overlap {overlap:.3g}")
        if not (abs(e_worst - PAPER["e"]) <= RESTITUTION_LIMIT):
            problems.append(f"restitution {e_worst:.3f} (mean {e:.3f})")
        if not (volume <= BALANCE_LIMIT):
            problems.append(f"volume balance {volume:.2g}")
        if not (imbalance <= BALANCE_LIMIT):
            problems.append(f"momentum balance {imbalance:.2g}")
        if lost or outside:
            problems.append(f"{lost} lost, {outside:g} outside the mesh")
        verdict = "inaccurate" if problems else "stable"
        reason = "; ".join(problems)
    return {"verdict": verdict, "reason": reason, "dt_over_Td": dt / vibration_period(kn), "dt": dt, "kn": kn,
            "largest_overlap": overlap, "restitution": e, "restitution_worst": e_worst, "courant_max": courant, "volume_error_max": volume,
            "imbalance_max": imbalance, "lost": lost, "outside_mesh": outside, "cfd_step": None}


def default_guard(v):
    """What fix stability/guard with its defaults (stop mode) does with this run's numbers."""
    ratio, overlap = v["dt_over_Td"], v["largest_overlap"]
    return ("stop: time step" if ratio > GUARD_STOP_DT else
            "stop: overlap" if overlap > GUARD_STOP_OVERLAP else
            "warn: time step" if ratio > 0.1 else "warn: overlap" if overlap > OVERLAP_LIMIT else "-")


def run_one(spec, base, end, quick):
    name, x, y, options = spec
    folder = os.path.join(base, name)
    done = os.path.join(folder, "verdict.json")
    guards = [] if "--guards" in options else ["--guards", "warn"]
    if os.path.basename(base).startswith("fb-"):  # the FB from its settled bed (made by its driver when missing)
        command = [FB_DRIVER, "--reduced", "--end", repr(end), "--ramp", "0.02", "--coat-start", repr(end)] + guards + options
    else:
        command = [DRIVER, "--umf", "annulus", "--end", repr(end), "--ramp", "0.02", "--coat-start", repr(end),
                   "--restart", runs.spun_up_bed()] + guards + options
    if os.path.exists(done):
        v = json.load(open(done))
        if v.get("command") == command[1:]:
            v["guard_default"] = default_guard(v)
            return name, x, y, v
    os.makedirs(folder, exist_ok=True)
    dt = float(options[options.index("--dem-dt") + 1]) if "--dem-dt" in options else PAPER["dt"]
    kn = float(options[options.index("--kn") + 1]) if "--kn" in options else PAPER["kn"]
    steps = int(options[options.index("--steps") + 1]) if "--steps" in options else 10
    # about 80 s of wall per simulated second at the paper's step (rfb-reduced, this machine): ten times that
    timeout = 120 + 10 * 80 * end * max(1.0, PAPER["dt"] / dt)
    timed_out = False
    with open(os.path.join(folder, "run.log"), "w") as log:
        p = subprocess.Popen(command + ["--run-dir", folder], stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
        try:
            status = p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            p.kill()
            status, timed_out = p.wait(), True
    v = classify(folder, status, timed_out, dt, kn)
    v.update(cfd_step=dt * steps, steps=steps, status=status, command=command[1:])
    v["guard_default"] = default_guard(v)
    with open(done + ".tmp", "w") as f:
        json.dump(v, f, indent=1)
    os.replace(done + ".tmp", done)
    print(f"stability_map: {name}: {v['verdict']}{' (' + v['reason'] + ')' if v['reason'] else ''}; dt/T_d {v['dt_over_Td']:.3g}, "
          f"overlap {v['largest_overlap']:.3g}, e {v['restitution']:.3f} (worst {v['restitution_worst']:.3f}), Co {v['courant_max']:.3g}", flush=True)
    return name, x, y, v


COLOURS = {"stable": "tab:green", "inaccurate": "tab:orange", "failed": "tab:red"}
AXES = {"dt-kn": ("DEM step / T_d (eq. 17)", "k_n (N/m)"), "G-u0": ("G", "u0 / u_mf (annulus)"),
        "cells-voidage": ("radial cell size / d", "voidage method"), "steps-u0": ("DEM steps per CFD step", "u0 / u_mf (annulus)"),
        "fb-dt": ("DEM step / T_d (eq. 17)", "k_n (N/m)"), "fb-steps": ("DEM steps per CFD step", "u0 / u_mf (Wen & Yu, 1 G)")}


def plot(name, rows, out):
    fig, ax = plt.subplots(figsize=(7.6, 4.2))
    ys = sorted({r[2] for r in rows}, key=lambda v: (isinstance(v, str), v))
    for _, x, y, v in rows:
        yi = ys.index(y)
        ax.scatter([x], [yi], s=160, color=COLOURS[v["verdict"]], edgecolor="k", zorder=3)
        label = {"failed": "F", "inaccurate": "I", "stable": ""}[v["verdict"]]
        if v["guard_default"].startswith("stop"):
            label += "*"
        ax.annotate(label, (x, yi), ha="center", va="center", fontsize=8, zorder=4)
        # what the knob moves: the worst restitution (dt-kn), the gas Courant number (the others)
        dem_map = name in ("dt-kn", "fb-dt")
        note = (f"e {v['restitution_worst']:.2f}" if dem_map else f"Co {v['courant_max']:.2g}")
        if math.isfinite(v["restitution_worst"] if dem_map else v["courant_max"]) and v["verdict"] != "failed":
            below = sorted({r[1] for r in rows}).index(x) % 2 == 0  # alternate: neighbours do not overlap
            ax.annotate(note, (x, yi - 0.25 if below else yi + 0.25), ha="center", va="top" if below else "bottom",
                        fontsize=6, zorder=4)
    ax.set_yticks(range(len(ys)))
    ax.set_yticklabels([f"{y:g}" if not isinstance(y, str) else y for y in ys])
    if name in ("G-u0", "steps-u0", "fb-steps"):
        ax.set_xscale("log")
    if name in ("dt-kn", "fb-dt"):
        ax.axvline(0.1, color="0.4", ls="--", lw=1)
        ax.axvline(CHAIN, color="tab:red", ls="-.", lw=1)
        ax.axvline(VERLET_PAIR, color="0.4", ls=":", lw=1)
        ax.text(0.1, len(ys) - 0.5, " T_d/10\n (paper)", fontsize=7, va="top", ha="right")
        ax.text(CHAIN, len(ys) - 0.5, " Verlet,\n chain\n (guard stop)", fontsize=7, va="top")
        ax.text(VERLET_PAIR, len(ys) - 0.5, " Verlet,\n pair", fontsize=7, va="top")
    ax.set_ylim(-0.6, len(ys) - 0.4)
    ax.set_xlabel(AXES[name][0])
    ax.set_ylabel(AXES[name][1])
    handles = [plt.Line2D([], [], marker="o", ls="", color=c, markeredgecolor="k", label=k) for k, c in COLOURS.items()]
    ax.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), title="* default guard\n  stops it", title_fontsize=7)
    ax.set_title(f"stability map {name}: " + ("reduced FB, 1 G" if name.startswith("fb-") else "reduced RFB, 10 G bed")
                 + ", short coupled runs", fontsize=9)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    save_figure(fig, os.path.join(out, f"map_{name}.png"), dpi=110)
    plt.close(fig)


def response_time(u0):
    """Particle response time m / K_p in the packed bed (eps 0.4) at slip u0 / eps with the paper's
    Ergun law (eq. 5): tau = rho_p (1 - eps) / beta."""
    eps, mu, rho = 0.4, 1.8e-5, 1.205
    beta = 150 * (1 - eps) ** 2 * mu / (eps * PAPER["d"] ** 2) + 1.75 * (1 - eps) * rho * (u0 / eps) / PAPER["d"]
    return PAPER["rho"] * (1 - eps) / beta


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--maps", default="dt-kn,G-u0,cells-voidage,steps-u0,fb-dt,fb-steps")
    p.add_argument("--end", type=float, default=None)
    p.add_argument("--jobs", type=int, default=2)
    a = p.parse_args()
    if a.jobs < 1 or (a.end is not None and not a.end > 0):
        sys.exit("stability_map.py: --jobs must be >= 1 and --end > 0")
    end = a.end or (0.02 if a.quick else 0.1)
    base = os.path.join(ROOT, "validation", "run", "stability-quick" if a.quick else "stability")
    maps = ["quick"] if a.quick else a.maps.split(",")
    specs = {m: runs_of(m, a.quick) for m in maps}
    runs.spun_up_bed()  # made once, before the runs that share it
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = {m: [pool.submit(run_one, s, os.path.join(base, m), end, a.quick) for s in specs[m]] for m in maps}
        for m in maps:
            results[m] = [f.result() for f in futures[m]]
    if a.quick:
        (n0, _, _, paper), (_, _, _, beyond), (_, _, _, stopped) = results["quick"]
        failures = []
        if paper["verdict"] != "stable":
            failures.append(f"the paper's point {n0} is {paper['verdict']} ({paper['reason']})")
        if beyond["verdict"] == "stable":
            failures.append("dt = 0.4 T_d is classified stable")
        if not (stopped["verdict"] == "failed" and stopped["reason"] == "stability guard: time step"):
            failures.append(f"dt = 0.4 T_d with the guard in stop mode: {stopped['verdict']} ({stopped['reason']}), "
                            "not stopped by the guard")
        for f in failures:
            print("stability_map: FAIL " + f)
        print(f"stability_map: quick: {3 - len(failures)} of 3 checks hold")
        sys.exit(1 if failures else 0)
    out = os.path.join(ROOT, "validation", "results", "stability_map")
    os.makedirs(out, exist_ok=True)
    header = ["map", "run", "x", "y", "verdict", "reason", "guard_default", "dt_over_Td", "dt", "kn", "steps", "cfd_step",
              "largest_overlap", "restitution", "restitution_worst", "courant_max", "volume_error_max", "imbalance_max", "lost", "outside_mesh"]
    with open(os.path.join(out, "stability_map.csv.tmp"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for m in maps:
            for name, x, y, v in results[m]:
                w.writerow([m, name, x, y] + [v.get(k) for k in header[4:]])
    os.replace(os.path.join(out, "stability_map.csv.tmp"), os.path.join(out, "stability_map.csv"))
    for m in maps:
        plot(m, results[m], out)
    summary = {"command": " ".join(["/usr/bin/python3", os.path.relpath(os.path.abspath(sys.argv[0]), ROOT)] + sys.argv[1:]),
               "commit": runs.git_commit(), "date": datetime.date.today().isoformat(), "end_s": end,
               "textbook": {"paper_dt_over_Td": 0.1, "verlet_pair_dt_over_Td": VERLET_PAIR,
                            "verlet_chain_dt_over_Td": CHAIN, "courant": 1.0,
                            "response_time_packed_s": {f"{m:g} u_mf (10 G)": response_time(m * 2.25977) for m in (1.0, 1.8, 3.0)},
                            "coupling_interval_s": {str(s): s * PAPER["dt"] for s in (1, 10, 200)}},
               "counts": {m: {k: sum(1 for r in results[m] if r[3]["verdict"] == k) for k in COLOURS} for m in maps}}
    for m in ("dt-kn", "fb-dt"):
        if m not in maps:
            continue
        boundary = {}
        for kn in sorted({r[2] for r in results[m]}):
            row = sorted((r for r in results[m] if r[2] == kn), key=lambda r: r[1])
            boundary[f"{kn:g}"] = {"largest stable dt/T_d": max((r[1] for r in row if r[3]["verdict"] == "stable"), default=None),
                                   "largest finished dt/T_d": max((r[1] for r in row if r[3]["verdict"] != "failed"), default=None),
                                   "smallest failed dt/T_d": min((r[1] for r in row if r[3]["verdict"] == "failed"), default=None)}
        summary["dt_boundary" if m == "dt-kn" else "fb_dt_boundary"] = boundary
    # the gas Courant number where the DEM step is the paper's (the RFB's other maps): what finished, what failed
    paper_step = [r[3] for m in maps if m not in ("dt-kn", "fb-dt", "fb-steps") for r in results[m]
                  if abs(r[3]["dt_over_Td"] - 0.0704) < 1e-3]
    finite = lambda v: v["courant_max"] if math.isfinite(v["courant_max"]) else float("inf")
    summary["courant_boundary"] = {
        "largest Co of a stable run": max((finite(v) for v in paper_step if v["verdict"] == "stable"), default=None),
        "smallest Co of a failed run": min((finite(v) for v in paper_step if v["verdict"] == "failed"), default=None),
        "failed runs (Co, reason)": sorted((finite(v), v["reason"]) for v in paper_step if v["verdict"] == "failed")}
    with open(os.path.join(out, "stability_map.json.tmp"), "w") as f:
        json.dump(summary, f, indent=1)
    os.replace(os.path.join(out, "stability_map.json.tmp"), os.path.join(out, "stability_map.json"))
    print(f"stability_map: wrote {out}: " + json.dumps(summary["counts"]))


if __name__ == "__main__":
    main()
