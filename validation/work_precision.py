#!/usr/bin/python3
"""Run time against error: the reduced coupled RFB (cases/rfb-reduced, 10 G, u0 = 1.8 u_mf of the
packed-annulus estimate, so that every setting runs the same experiment) at one knob away from the
paper's settings at a time, each run's quantities of interest against a reference.

Reference: the most accurate settings affordable here (DEM step 7.5e-6 s = T_d/28, CFD step 3.75e-5 s,
24 radial cells, divided voidage smoothed over 2 mm), run from three spun-up beds that differ by
the seed of their initial velocities. The noise floor of each quantity is the sample standard
deviation over those three: what two runs of the same settings differ by. An error below it is
reported as such ("< floor"), not as zero.

Quantities (coating from 0.3 s, the run to --end, default 1.8 s):
  cv            Cv(t) of C_m (paper eq. 19): RMS over coating times >= 0.1 s of its relative
                difference from the reference mean
  circ_paper    mean circulation time by the paper's estimator (100 tracked particles): relative
  circ_exact    mean circulation time of every particle at every step: relative
  drop          mean bed pressure drop over t >= 0.5 s: relative
  inner_radius  mean inner bed radius over t >= 0.5 s: relative
  profile       radial solid-fraction profile: L1 difference over the reference's L1 norm
Cost: cfdDemFoam's CPU time (its ExecutionTime; on 2 ranks the master's times 2), in one run of this
script (two runs at a time on the 2 cores; CPU time is what such sharing disturbs least).

The fast preset's candidates (PRESET_CANDIDATES, chosen by hand: the paper's point, the numerics
points cheaper than it but for those with 8 radial cells, the fast point's neighbours) are run
from all three beds too, and the presets are chosen from the errors of their mean
quantities (presets()): one run's Cv wanders by more than the floor. The candidates that are one
model (SAME_MODEL_PAIRS: with and without a 1 mm skin, which changes only the order of the sums)
measure how far two three-bed means of one model differ (mean_noise()), reported beside the floor.

Output: validation/results/work_precision/ (work_precision.csv, work_precision.md: the table and the
candidates' table with how far two three-bed means of one model differ,
work_precision.json with the command, commit, date and run version, wp_<quantity>.png: cost
against error with the Pareto front marked).
Runs are reused when done (results/ and summary.txt of the run folder, same options and
rfbcoating.runs.run_version), so the study continues where it stopped. Runs on several ranks go
alone, after the serial ones.

  validation/work_precision.py [--quick] [--end 1.8] [--jobs 2] [--points a,b,...]

--quick (ctest, label validation): the reference on one bed and the paper's point, 0.5 s each:
the pipeline end to end (runs, errors, plots), not asserted."""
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
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, ".."))
from rfbcoating import results as rr, runs  # noqa: E402

DRIVER = os.path.join(ROOT, "cases", "rfb-reduced", "Allrun")
REFERENCE = ["--dem-dt", "7.5e-06", "--steps", "5", "--radial-cells", "24", "--voidage", "divided",
             "--voidage-smoothing", "0.002"]
# one knob away from the paper's settings (dt 1.5e-5 s = T_d/14, 10 DEM steps per CFD step, 12 radial
# cells graded 0.5, centre voidage, Ergun/Wen & Yu, viscous, rotating frame, serial), and combinations
POINTS = {
    "paper": [],
    "dt3e-5": ["--dem-dt", "3e-05", "--steps", "5"],
    "dt7.5e-6": ["--dem-dt", "7.5e-06", "--steps", "20"],
    "soft-kn1250": ["--kn", "1250", "--dem-dt", "3e-05", "--steps", "5"],
    "soft-kn500": ["--kn", "500", "--dem-dt", "4.74e-05", "--steps", "3"],
    "soft-kn300": ["--kn", "300", "--dem-dt", "6.12e-05", "--steps", "2"],
    "steps1": ["--steps", "1"],
    "steps5": ["--steps", "5"],
    "steps20": ["--steps", "20"],
    "steps50": ["--steps", "50"],
    "radial8": ["--radial-cells", "8"],
    "radial24": ["--radial-cells", "24"],
    "tangential60": ["--tangential-cells", "60"],
    "divided": ["--voidage", "divided"],
    "smoothed": ["--voidage", "divided", "--voidage-smoothing", "0.002"],
    "DiFelice": ["--drag", "DiFelice"],
    "inviscid": ["--inviscid"],
    "np2": ["--np", "2"],
    "soft-kn500-steps6-radial8": ["--kn", "500", "--dem-dt", "4.74e-05", "--steps", "6", "--radial-cells", "8"],
    "soft-kn500-steps6": ["--kn", "500", "--dem-dt", "4.74e-05", "--steps", "6"],
    # the neighbour skin: the lists are rebuilt on simulated time, so a longer DEM step has fewer steps
    # between builds and a larger skin pays there (docs/work-precision.md, the neighbour builds)
    "skin1mm": ["--skin", "0.001"],
    "soft-kn300-skin1mm": ["--kn", "300", "--dem-dt", "6.12e-05", "--steps", "2", "--skin", "0.001"],
    # the softer springs with the gas solved less often (a CFD step of 2.4e-4 and 3.7e-4 s)
    "soft-kn300-steps4": ["--kn", "300", "--dem-dt", "6.12e-05", "--steps", "4"],
    "soft-kn300-steps4-skin1mm": ["--kn", "300", "--dem-dt", "6.12e-05", "--steps", "4", "--skin", "0.001"],
    "soft-kn300-steps6-skin1mm": ["--kn", "300", "--dem-dt", "6.12e-05", "--steps", "6", "--skin", "0.001"],
    # the fast point of 2026-12-25 (k_n 500) with the larger skin and the gas every 4 DEM steps
    "soft-kn500-skin1mm": ["--kn", "500", "--dem-dt", "4.74e-05", "--steps", "3", "--skin", "0.001"],
    "soft-kn500-steps4": ["--kn", "500", "--dem-dt", "4.74e-05", "--steps", "4"],
    "soft-kn500-steps4-skin1mm": ["--kn", "500", "--dem-dt", "4.74e-05", "--steps", "4", "--skin", "0.001"],
    "flux": ["--coating", "flux"],
    "shadow": ["--coating", "shadow"],
    "lab": ["--frame", "lab"],
}
QUANTITIES = ["cv", "circ_paper", "circ_exact", "drop", "inner_radius", "profile"]


# Points that change the model, not the numerics: measured like the others, never a preset.
MODEL_CHOICES = {"DiFelice", "inviscid", "flux", "shadow", "lab"}


def bed(seed):
    """The spun-up 10 G bed of this seed (cases/rfb-dem, made when missing)."""
    return runs.spun_up_bed(seed)


def run(name, options, seed, end, base):
    folder = os.path.join(base, f"{name}-seed{seed}")
    # the lab frame starts from the bed spun up in the lab frame (the driver's default, made when
    # missing): another bed, so its errors hold the bed-to-bed spread the noise floor measures
    lab = "--frame" in options and options[options.index("--frame") + 1] == "lab"
    command = [DRIVER, "--umf", "annulus", "--end", repr(end)] + ([] if lab else ["--restart", bed(seed)]) + options
    stamp = os.path.join(folder, "work_precision_options.json")
    key = command[1:] + [runs.run_version(command)]  # a run of an older solver is made again
    if os.path.exists(os.path.join(folder, "summary.txt")) and os.path.exists(stamp) and json.load(open(stamp)) == key:
        return folder
    os.makedirs(folder, exist_ok=True)
    if os.path.exists(stamp):
        os.remove(stamp)
    with open(os.path.join(folder, "driver.log"), "w") as log:
        r = subprocess.run(command + ["--run-dir", folder], stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    if r.returncode != 0:
        print(f"work_precision: {name} seed {seed} failed (exit {r.returncode}): see {folder}/driver.log", flush=True)
        return None
    with open(stamp + ".tmp", "w") as f:
        json.dump(key, f)
    os.replace(stamp + ".tmp", stamp)
    print(f"work_precision: {name} seed {seed} done", flush=True)
    return folder


def cost(folder, options):
    """cfdDemFoam's CPU seconds (ExecutionTime of its log; times the ranks)."""
    text = open(os.path.join(folder, "log.cfdDemFoam"), errors="replace").read()
    m = re.findall(r"ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s", text)
    if not m:
        return math.nan, math.nan
    ranks = int(options[options.index("--np") + 1]) if "--np" in options else 1
    return float(m[-1][0]) * ranks, float(m[-1][1])


def quantities(folder):
    """The quantities of interest of one run."""
    res = rr.read(os.path.join(folder, "results"))
    coating = res.coating  # time: the run's; the coating time starts at the manifest's coating_start
    t = np.asarray(coating["time"], float) - float(res.manifest["coating_start"])
    cv = np.asarray(coating["cv"], float)
    exact, paper = runs.circulation_times(folder)
    drop = res.pressure_drop
    td, dp = np.asarray(drop["time"], float), np.asarray(drop["dp"], float)
    height = res.bed_height
    th, hv = np.asarray(height["time"], float), np.asarray(height["value"], float)
    prof = res.radial_profile
    return {"cv_series": (t, cv), "circ_paper": paper["mean_s"], "circ_exact": exact,
            "drop": float(dp[td >= 0.5].mean()) if (td >= 0.5).any() else float(dp[len(dp) // 2:].mean()),
            "inner_radius": 0.06 - (float(hv[th >= 0.5].mean()) if (th >= 0.5).any() else float(hv[len(hv) // 2:].mean())),
            "profile": (np.asarray(prof["r"], float), np.asarray(prof["solid_fraction"], float))}


def cv_error(series, ref_t, ref_cv):
    t, cv = series
    keep = ref_t >= 0.1
    mine = np.interp(ref_t[keep], t, cv)
    return float(np.sqrt(np.mean(((mine - ref_cv[keep]) / ref_cv[keep]) ** 2)))


def profile_error(profile, ref_r, ref_phi):
    r, phi = profile
    mine = np.interp(ref_r, r, phi)
    return float(np.trapz(np.abs(mine - ref_phi), ref_r) / np.trapz(np.abs(ref_phi), ref_r))


def errors(q, ref):
    out = {"cv": cv_error(q["cv_series"], ref["cv_t"], ref["cv"]),
           "profile": profile_error(q["profile"], ref["r"], ref["phi"])}
    for k in ("circ_paper", "circ_exact", "drop", "inner_radius"):
        out[k] = abs(q[k] - ref[k]) / abs(ref[k])
    return out


def mean_quantities(qs):
    """The quantities of several runs of the same settings, averaged: Cv(t) and the radial profile
    on the first run's times and radii (up to the shortest run), the scalars as their mean."""
    t = qs[0]["cv_series"][0]
    t = t[t <= min(q["cv_series"][0][-1] for q in qs)]
    r = qs[0]["profile"][0]
    mean = {"cv_series": (t, np.array([np.interp(t, *q["cv_series"]) for q in qs]).mean(axis=0)),
            "profile": (r, np.array([np.interp(r, *q["profile"]) for q in qs]).mean(axis=0))}
    for k in ("circ_paper", "circ_exact", "drop", "inner_radius"):
        mean[k] = float(np.mean([q[k] for q in qs]))
    return mean


def as_reference(mean):
    """Quantities (of one run or a mean) in the form errors() takes as its reference."""
    ref = {"cv_t": mean["cv_series"][0], "cv": mean["cv_series"][1], "r": mean["profile"][0], "phi": mean["profile"][1]}
    for k in ("circ_paper", "circ_exact", "drop", "inner_radius"):
        ref[k] = mean[k]
    return ref


def reference(qs):
    """The mean of the reference runs, and the noise floor of each quantity (sample standard
    deviation of the single runs' errors against that mean, with n/(n-1) for the mean they are in)."""
    ref = as_reference(mean_quantities(qs))
    n = len(qs)
    floor = {}
    if n > 1:
        single = [errors(q, ref) for q in qs]
        for k in QUANTITIES:
            floor[k] = float(np.sqrt(np.mean([s[k] ** 2 for s in single]) * n / (n - 1)))
    return ref, floor


def failure_reason(name, seed, base):
    """The first line of cfdDemFoam's fatal error of a failed run, else the driver's last line."""
    folder = os.path.join(base, f"{name}-seed{seed}")
    for log in ("log.cfdDemFoam", "driver.log"):
        path = os.path.join(folder, log)
        if not os.path.exists(path):
            continue
        lines = [line.strip() for line in open(path, errors="replace")]
        for i, line in enumerate(lines):
            if "FOAM FATAL" in line:
                text = next((m for m in lines[i + 1:] if m), "")
                return text.split(":")[0] if text else "FOAM FATAL ERROR"
        if log == "driver.log" and lines:
            return lines[-1]
    return "no log"


def write_table(rows, floor, ref, path, candidates=(), noise=None):
    """The study as a Markdown table (docs/work-precision.md shows it): errors in per cent, bold
    when below the noise floor (not distinguishable from the reference); then the table of the
    preset candidates over three beds, when there are any, with how far two three-bed means of one
    model differ (mean_noise) below it."""
    lines = table_lines(rows, floor)
    lines += ["", f"Reference values: circulation time {ref['circ_paper']:.3f} s (paper's estimator) / "
              f"{ref['circ_exact']:.3f} s (exact), bed drop {ref['drop']:.0f} Pa, inner radius "
              f"{1000 * ref['inner_radius']:.1f} mm, Cv {ref['cv'][-1]:.3f} at the end of the coating."]
    if candidates:
        lines += ["", "The fast preset's candidates over the three beds of the reference: the errors of their mean "
                  "quantities, the mean CPU time, the speed against the paper point's mean.", ""]
        lines += table_lines(candidates, floor)
        if noise:
            lines.append(f"| same-model three-bed means (RMS over {len(noise['pairs'])} pairs) | | | | "
                         + " | ".join("%.1f" % (100 * noise["rms"][k]) for k in QUANTITIES) + " |")
            lines += ["", "The last line: the RMS difference between the three-bed means of two points that are one "
                      "model (" + ", ".join(f"{a} and {b}" for a, b in (p["points"] for p in noise["pairs"]))
                      + ": the 1 mm skin changes only the order of the sums): how far two three-bed means "
                      "of one model differ, the yardstick for a candidate's mean against the reference's."]
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(path + ".tmp", path)


def table_lines(rows, floor):
    head = "| point | options | CPU s | speed vs paper | " + " | ".join(QUANTITIES) + " |"
    lines = [head, "|" + "---|" * (4 + len(QUANTITIES))]
    for r in rows:
        if r["failed"]:
            lines.append(f"| {r['point']} | `{r['options']}` | failed: {r['reason']} |" + " |" * (1 + len(QUANTITIES)))
            continue
        cells = []
        for k in QUANTITIES:
            v = "%.1f" % (100 * r[k])
            cells.append(f"**{v}**" if k in floor and r[k] < floor[k] else v)
        lines.append(f"| {r['point']} | `{r['options'] or '(Table 2)'}` | {r['cpu_s']:.0f} | {r['speedup_vs_paper']:.2f} | "
                     + " | ".join(cells) + " |")
    if floor:
        lines.append("| noise floor (3 seeds) | | | | " + " | ".join("%.1f" % (100 * floor[k]) for k in QUANTITIES) + " |")
    return lines


def candidate_rows(done, seeds, ref, floor, base):
    """The PRESET_CANDIDATES run from every bed: the errors of their mean quantities (mean_quantities)
    against the reference, their mean CPU time, their speed against the paper point's mean. A point
    with a failed run gets a failed row naming the bed and the reason; a study on one bed (--quick)
    has no rows."""
    runs_of = {}
    for (name, options, seed), folder in done:
        if name in PRESET_CANDIDATES:
            runs_of.setdefault(name, (options, {}))[1][seed] = folder
    rows = []
    for name, (options, folders) in runs_of.items():
        if len(seeds) < 2:
            continue
        lost = [s for s in seeds if folders.get(s) is None]
        if lost:
            rows.append({"point": name, "options": " ".join(options), "seeds": len(seeds), "failed": True,
                         "reason": "; ".join(f"bed {s}: {failure_reason(name, s, base)}" for s in lost)})
            continue
        fs = [folders[s] for s in seeds]
        row = {"point": name, "options": " ".join(options), "seeds": len(seeds), "failed": False,
               "cpu_s": float(np.mean([cost(f, options)[0] for f in fs]))}
        row.update(errors(mean_quantities([quantities(f) for f in fs]), ref))
        rows.append(row)
    add_ratios(rows, floor)
    return rows


def add_ratios(rows, floor):
    """Each measured row's speed against the paper point's row among them and its errors in noise
    floors (NaN where there is no paper row or no floor)."""
    measured = [r for r in rows if not r["failed"]]
    paper_cost = next((r["cpu_s"] for r in measured if r["point"] == "paper"), math.nan)
    for r in measured:
        r["speedup_vs_paper"] = paper_cost / r["cpu_s"] if r["cpu_s"] else math.nan
        for k in QUANTITIES:
            r[k + "_vs_floor"] = r[k] / floor[k] if floor.get(k) else math.nan
    return paper_cost


def pareto(points):
    """Indices of the (cost, error) points no other point beats in both."""
    front = []
    for i, (c, e) in enumerate(points):
        if not any((c2 <= c and e2 <= e) and (c2 < c or e2 < e) for j, (c2, e2) in enumerate(points) if j != i):
            front.append(i)
    return front


FAST_FLOORS = 2.0  # fast: Cv and the exact circulation time within this many noise floors (see presets())

# The candidates of the fast preset, and the paper's point they are measured against, run from all
# three beds of the reference: a single run's Cv wanders by more than the floor between runs that
# differ only in rounding (2026-12-25: the paper's settings 2.8 % from the reference, the same with a
# 1 mm neighbour skin 4.4 %, on 2 ranks 2.5 %), so a choice among points a floor or two apart needs
# the mean over beds. The numerics points cheaper than the paper's in the single-bed study but for
# the two with 8 radial cells (14-16 % off in Cv from one bed), and the fast point's neighbours
# (a 1 mm skin, the gas every 4 DEM steps), added after it was chosen.
PRESET_CANDIDATES = ("paper", "dt3e-5", "soft-kn1250", "soft-kn500", "soft-kn300", "steps20", "steps50",
                     "soft-kn500-steps6", "skin1mm", "soft-kn300-skin1mm", "soft-kn300-steps4",
                     "soft-kn300-steps4-skin1mm", "soft-kn300-steps6-skin1mm", "soft-kn500-skin1mm",
                     "soft-kn500-steps4", "soft-kn500-steps4-skin1mm")


# Pairs of candidates that are one model: a 1 mm neighbour skin changes only the order of the sums
# (the lists are rebuilt before a pair can touch unseen), so the two points' three-bed means differ
# by the wander of three-bed means alone (sqrt(2) times one mean's noise): the yardstick for a
# candidate's three-bed mean against the reference's; the noise floor is a single run's.
SAME_MODEL_PAIRS = (("paper", "skin1mm"), ("soft-kn300", "soft-kn300-skin1mm"),
                    ("soft-kn300-steps4", "soft-kn300-steps4-skin1mm"), ("soft-kn500", "soft-kn500-skin1mm"),
                    ("soft-kn500-steps4", "soft-kn500-steps4-skin1mm"))


def mean_noise(done, seeds):
    """Per SAME_MODEL_PAIRS pair whose six runs all finished, the difference of the two three-bed
    means (errors(), the second as the reference), and their RMS over the pairs: how far two
    three-bed means of one model differ, measured. {} with fewer than two beds or no complete pair."""
    folders = {}
    for (name, _, seed), folder in done:
        folders[(name, seed)] = folder
    pairs = []
    for a, b in SAME_MODEL_PAIRS:
        fs = [[folders.get((n, s)) for s in seeds] for n in (a, b)]
        if len(seeds) < 2 or any(f is None for f in fs[0] + fs[1]):
            continue
        qa, qb = (mean_quantities([quantities(f) for f in group]) for group in fs)
        pairs.append({"points": [a, b], "differences": errors(qa, as_reference(qb))})
    if not pairs:
        return {}
    rms = {k: float(np.sqrt(np.mean([p["differences"][k] ** 2 for p in pairs]))) for k in QUANTITIES}
    return {"pairs": pairs, "rms": rms}


def presets(ok, floor, paper_cost, ref_costs):
    """The presets of the case drivers (--preset, cases/common/driver_lib.sh) from the study's rows
    `ok` (the PRESET_CANDIDATES over three beds, or the single-bed points where those are not run):
    accurate = the reference; paper = the paper's settings; fast = the cheapest point of the numerics
    (not MODEL_CHOICES), cheaper than the paper's, whose Cv(t) and exact circulation time are within
    FAST_FLOORS noise floors of the reference. When no point is (the paper's settings themselves are
    not: the centre voidage on the cases' grid puts Cv 2-4 floors from the reference), fast is the
    cheapest point that is cheaper than the paper's and no further from the reference than the
    paper's point plus one floor, on both: the paper's answer for less. The issue's target, 3x
    cheaper than paper, is reported as measured."""
    def entry(r):
        return {"point": r["point"], "options": r["options"], "cpu_s": r["cpu_s"], "speedup_vs_paper": r["speedup_vs_paper"],
                "errors": {k: r[k] for k in QUANTITIES}, "errors_in_floors": {k: r[k] / floor[k] for k in QUANTITIES if floor.get(k)}}
    if not floor:  # one reference seed (--quick): no floor, no fast preset
        return {"rule_fast": "no noise floor with one reference seed", "fast": None, "paper": None, "accurate": None,
                "fast_target_3x_met": False}
    numerics = [r for r in ok if r["point"] not in MODEL_CHOICES]
    paper = next((r for r in ok if r["point"] == "paper"), None)
    # fast is cheaper than the paper's settings, or it is no preset of that name (the 2026-12-25 study's
    # one point within two floors, 5 DEM steps per CFD step, costs 1.25 times the paper's)
    cheaper = [r for r in numerics if r["point"] != "paper" and (paper is None or r["cpu_s"] < paper["cpu_s"])]
    near = [r for r in cheaper if r["cv"] <= FAST_FLOORS * floor["cv"] and r["circ_exact"] <= FAST_FLOORS * floor["circ_exact"]]
    rule = f"cheapest cheaper than paper with cv and circ_exact within {FAST_FLOORS:g} noise floors of the reference"
    if not near and paper:
        near = [r for r in cheaper if all(r[k] <= paper[k] + floor[k] for k in ("cv", "circ_exact"))]
        rule = (f"no point within {FAST_FLOORS:g} noise floors of the reference (the paper's settings neither): the cheapest "
                "cheaper than paper with cv and circ_exact at most one noise floor above the paper point's")
    fast = min(near, key=lambda r: r["cpu_s"]) if near else None
    return {"rule_fast": rule,
            "fast": entry(fast) if fast else None, "paper": entry(paper) if paper else None,
            "accurate": {"options": " ".join(REFERENCE), "cpu_s": float(np.mean(ref_costs)),
                         "speedup_vs_paper": paper_cost / float(np.mean(ref_costs)), "errors": "the reference (noise floor)"},
            "fast_target_3x_met": bool(fast and fast["speedup_vs_paper"] >= 3.0)}


def plot(quantity, rows, floor, paper_cost, out, means=()):
    fig, ax = plt.subplots(figsize=(7, 4.6))
    if means:
        ax.scatter([r["cpu_s"] for r in means], [max(r[quantity], 1e-6) for r in means], facecolors="none",
                   edgecolors="tab:green", marker="s", s=36, zorder=2, label="preset candidates, mean of 3 beds")
    pts = [(r["cpu_s"], max(r[quantity], 1e-6)) for r in rows]
    front = set(pareto([(c, e) for c, e in pts]))
    for i, (r, (c, e)) in enumerate(zip(rows, pts)):
        ax.scatter([c], [e], color="tab:red" if i in front else "tab:blue", zorder=3, s=30)
        ax.annotate(r["point"], (c, e), fontsize=6, xytext=(3, 2), textcoords="offset points")
    fx = sorted((pts[i] for i in front))
    ax.plot([p[0] for p in fx], [p[1] for p in fx], color="tab:red", lw=1, label="Pareto front")
    if quantity in floor:
        ax.axhline(floor[quantity], color="0.4", ls="--", lw=1, label=f"noise floor (3 seeds) {floor[quantity]:.3g}")
    ax.axvline(paper_cost, color="0.6", ls=":", lw=1, label="paper's settings")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("cfdDemFoam CPU time (s)")
    ax.set_ylabel(f"error of {quantity} against the reference")
    ax.legend(fontsize=7)
    ax.set_title(f"work-precision: {quantity} (reduced RFB, 10 G, 1.8 u_mf)", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    rr.save_figure(fig, os.path.join(out, f"wp_{quantity}.png"), dpi=110)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--end", type=float, default=None)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--points", default=None, help="comma-separated names (default all): " + " ".join(POINTS))
    a = p.parse_args()
    end = a.end or (0.5 if a.quick else 1.8)
    if not end > 0.4 or a.jobs < 1:
        sys.exit("work_precision.py: --end must be > 0.4 s (the spray opens at 0.3 s) and --jobs >= 1")
    names = ["paper"] if a.quick else (a.points.split(",") if a.points else list(POINTS))
    unknown = [n for n in names if n not in POINTS]
    if unknown:
        sys.exit(f"work_precision.py: --points: unknown {', '.join(unknown)} (known: {' '.join(POINTS)})")
    seeds = [1] if a.quick else [1, 2, 3]
    base = os.path.join(ROOT, "validation", "run", "work-precision-quick" if a.quick else "work-precision")
    for s in seeds:
        bed(s)
    jobs = [("reference", REFERENCE, s) for s in seeds] + [(n, POINTS[n], 1) for n in names]
    # the fast preset's candidates from the reference's other beds too, after the single-bed points
    jobs += [(n, POINTS[n], s) for n in names if n in PRESET_CANDIDATES for s in seeds[1:]]
    # A run on several ranks goes alone, after the others: MPI ranks wait by spinning, and one
    # sharing the 2 cores with another run measured many times slower, not a cost of its settings.
    serial = [j for j in jobs if "--np" not in j[1]]
    parallel = [j for j in jobs if "--np" in j[1]]
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        done = list(pool.map(lambda j: (j, run(j[0], j[1], j[2], end, base)), serial))
    done += [(j, run(j[0], j[1], j[2], end, base)) for j in parallel]
    refs = [folder for (name, _, _), folder in done if name == "reference" and folder]
    if len(refs) != len(seeds):
        sys.exit("work_precision.py: a reference run failed: no errors without it")
    ref, floor = reference([quantities(f) for f in refs])
    rows = []
    for (name, options, seed), folder in done:
        if seed != 1 and name != "reference":
            continue  # a candidate's other beds: candidate_rows
        if name == "reference" or folder is None:
            if folder is None:
                rows.append({"point": name, "options": " ".join(options), "failed": True,
                             "reason": failure_reason(name, seed, base)})
            continue
        cpu, wall = cost(folder, options)
        row = {"point": name, "options": " ".join(options), "cpu_s": cpu, "wall_s": wall, "failed": False}
        row.update(errors(quantities(folder), ref))
        rows.append(row)
    ref_costs = [cost(f, REFERENCE)[0] for f in refs]
    ok = [r for r in rows if not r["failed"]]
    paper_cost = add_ratios(rows, floor)
    candidates = candidate_rows(done, seeds, ref, floor, base)
    noise = mean_noise(done, seeds)
    measured = [r for r in candidates if not r["failed"]]
    out = os.path.join(ROOT, "validation", "run", "work-precision-quick") if a.quick else \
        os.path.join(ROOT, "validation", "results", "work_precision")
    os.makedirs(out, exist_ok=True)
    header = ["point", "options", "failed", "reason", "cpu_s", "wall_s", "speedup_vs_paper"] + \
             [c for k in QUANTITIES for c in (k, k + "_vs_floor")]
    with open(os.path.join(out, "work_precision.csv.tmp"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=header, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    os.replace(os.path.join(out, "work_precision.csv.tmp"), os.path.join(out, "work_precision.csv"))
    for k in QUANTITIES:
        if ok:
            plot(k, ok, floor, paper_cost, out, measured)
    write_table(rows, floor, ref, os.path.join(out, "work_precision.md"), candidates, noise)
    summary = {"command": " ".join(["/usr/bin/python3", os.path.relpath(os.path.abspath(sys.argv[0]), ROOT)] + sys.argv[1:]),
               "commit": runs.git_commit(), "date": datetime.date.today().isoformat(), "run_version": runs.RUN_VERSION, "divided_voidage_version": runs.DIVIDED_VOIDAGE_VERSION,
               "end_s": end,
               "reference": {"options": " ".join(REFERENCE), "seeds": seeds, "cpu_s": ref_costs,
                             "values": {k: ref[k] for k in ("circ_paper", "circ_exact", "drop", "inner_radius")},
                             "cv_at_end": float(ref["cv"][-1])},
               "noise_floor": floor, "paper_cpu_s": paper_cost,
               "fronts": {k: [ok[i]["point"] for i in pareto([(r["cpu_s"], r[k]) for r in ok])] for k in QUANTITIES}}
    summary["three_bed_mean_noise"] = noise
    summary["candidates_3_beds"] = [{k: r[k] for k in ["point", "options", "seeds", "failed"]
                                     + (["reason"] if r["failed"] else ["cpu_s", "speedup_vs_paper"] + QUANTITIES)}
                                    for r in candidates]
    # the presets from the candidates' means where they ran (the paper's among them), else from seed 1
    chosen_from = measured if any(r["point"] == "paper" for r in measured) else ok
    chosen_paper_cost = next((r["cpu_s"] for r in chosen_from if r["point"] == "paper"), paper_cost)
    summary["presets"] = presets(chosen_from, floor, chosen_paper_cost, ref_costs)
    summary["presets"]["chosen_from"] = "candidates_3_beds" if chosen_from is measured else "points (seed 1)"
    with open(os.path.join(out, "work_precision.json.tmp"), "w") as f:
        json.dump(summary, f, indent=1)
    os.replace(os.path.join(out, "work_precision.json.tmp"), os.path.join(out, "work_precision.json"))
    print("%-28s %8s %7s " % ("point", "CPU s", "x paper") + " ".join("%12s" % k for k in QUANTITIES))
    for r in rows:
        if r["failed"]:
            print("%-28s failed" % r["point"])
            continue
        cells = []
        for k in QUANTITIES:
            below = k in floor and r[k] < floor[k]
            cells.append("%12s" % (("<floor " if below else "") + "%.3g" % r[k]))
        print("%-28s %8.1f %7.2f " % (r["point"], r["cpu_s"], r["speedup_vs_paper"]) + " ".join(cells))
    print("%-28s %8s %7s " % ("noise floor", "", "") + " ".join("%12.3g" % floor.get(k, math.nan) for k in QUANTITIES))
    for r in candidates:
        if r["failed"]:
            print("%-28s failed: %s" % (r["point"] + " (3 beds)", r["reason"]))
            continue
        print("%-28s %8.1f %7.2f " % (r["point"] + " (3 beds)", r["cpu_s"], r["speedup_vs_paper"])
              + " ".join("%12.3g" % r[k] for k in QUANTITIES))
    fast = summary["presets"]["fast"]
    print(f"work_precision: preset fast = {fast['point'] if fast else 'none'}"
          + (f" ({fast['options']}): {fast['speedup_vs_paper']:.2f}x cheaper than paper" if fast else "")
          + f"; the 3x target {'is' if summary['presets']['fast_target_3x_met'] else 'is not'} met")
    print(f"work_precision: wrote {out}")


if __name__ == "__main__":
    main()
