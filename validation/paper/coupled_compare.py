#!/usr/bin/python3
"""The reduced coupled RFB (10 G, 1.8 u_mf, the default operating point) in the lab frame against
the rotating frame, and on 2 ranks against 1, compared with rfb-compare (docs/results-format.md)
against the seed-to-seed spread.

A bed is chaotic: runs that differ in the last bit differ in detail. The tolerances therefore
come from rotating-frame runs on 1 rank whose spun-up beds differ only by the seed of their
initial velocities (the seed runs of validation/paper/fig10_cv_G.py at 10 G, --seeds, default 3:
seeds 2 and 3 against seed 1): for each metric of rfb-compare,
    tolerance = max(--factor x the largest |seed k - seed 1|, rfb-compare's own sampling-error tolerance),
(--factor 3: two pairs estimate the spread roughly). Then
    lab frame against rotating (seed 1) and 2 ranks against 1 rank (seed 1)
must hold every metric (rfb-compare exit 0). Every run is cut to the same coupled time [0, --end]
(the seed runs are the 5.3 s runs of validation/paper/fig10_cv_G.py, made when missing). The lab
run is that of validation/coupled_frame_equivalence.py, the 2-rank run is this script's; both are
made when missing and reused when complete (paper_runs.run_case).

Writes validation/results/coupled_compare/: the tolerances (tolerances.json), one rfb-compare report
per pair (seed2/, seed3/, lab/, np2/: report.md, metrics.json, PNG) and summary.json (command, commit,
date, verdicts). Exit 0 when both comparisons hold, 1 when one fails, 2 when a run or a tool
fails. With --quick (0.6 s runs, into validation/run/paper-quick/coupled_compare/) a study: it
asserts nothing; it checks that the runs, the writers and rfb-compare work end to end.

  validation/paper/coupled_compare.py [--end 3.3] [--factor 3] [--quick]"""
import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np

import paper_runs as pr
from rfbcoating import results
from rfbcoating.runs import build_bin

TIMED = ("coating", "particles_cm", "pressure_drop", "bed_height")


def results_cut(run, end, out):
    """out: the run's rfb-results/1 folder with every timed table cut to coupled t <= end. The run's
    own results/ is written by the driver; a run made before the drivers wrote it gets one from
    cases/common/write_results.py."""
    source = os.path.join(run, "results")
    if not os.path.exists(os.path.join(source, "manifest.json")):
        command = [sys.executable, os.path.join(pr.ROOT, "cases", "common", "write_results.py"), run, "--kind", "rfb",
                   "--case", "rfb-reduced", "--G", "10", "--u0", repr(pr.case_value(run, "superficialVelocity")),
                   "--u0-over-umf", "1.8", "--notes", "written afterwards by validation/paper/coupled_compare.py"]
        if subprocess.run(command).returncode != 0:
            sys.exit(f"coupled_compare: write_results.py failed on {run}")
    r = results.read(source)
    tables = {}
    for name in ("coating", "particles_cm", "circulation", "pressure_drop", "radial_profile", "bed_height"):
        table = getattr(r, name)
        if table is not None and name in TIMED:
            keep = table["time"] <= end + 1e-9
            table = {k: v[keep] for k, v in table.items()}
        tables[name] = table
    shutil.rmtree(out, ignore_errors=True)
    return results.write(out, r.manifest, **tables)


def rfb_compare(a, b, out, tolerances=None):
    """rfb-compare A B --out OUT [--tolerances FILE]: (exit status, metrics of metrics.json)."""
    # paths relative to the repository root, run from there: the committed reports name no machine's folders
    def rel(path):
        return os.path.relpath(path, pr.ROOT)
    command = [os.path.join(os.path.abspath(build_bin()), "rfb-compare"),
               rel(a), rel(b), "--out", rel(out)] + (["--tolerances", rel(tolerances)] if tolerances else [])
    print("coupled_compare: " + " ".join(command), flush=True)
    status = subprocess.run(command, cwd=pr.ROOT).returncode
    if status not in (0, 1):
        sys.exit(f"coupled_compare: rfb-compare failed ({status}) on {a} {b}")
    return status, json.load(open(os.path.join(out, "metrics.json")))["metrics"]


def main():
    p = pr.parser(__doc__, end=False, seeds=True)
    p.add_argument("--end", type=float, default=3.3, help="coupled simulated time of the compared runs, s")
    p.add_argument("--factor", type=float, default=3.0, help="tolerance in units of the seed-to-seed difference")
    a = p.parse_args()
    end = pr.QUICK_END if a.quick else a.end
    seeds = pr.seeds_of(a)
    if len(seeds) < 2:
        seeds = [1, 2]  # the spread needs a second bed, in quick mode too
    out = (os.path.join(pr.ROOT, "validation", "run", "paper-quick", "coupled_compare") if a.quick
           else os.path.join(pr.ROOT, "validation", "results", "coupled_compare"))
    work = os.path.join(pr.ROOT, "validation", "run", "paper-quick" if a.quick else "paper", "coupled_compare")
    os.makedirs(out, exist_ok=True)
    rotating = pr.rfb("rfb-G10-1.8umf", 10, 1.8, pr.RFB_END, a.quick)
    options = ["--G", "10", "--umf-multiple", "1.8", "--end", repr(end),
               "--cone-height", "%g" % pr.case_value(rotating, "coneHeight")]
    runs = {"rotating": rotating}
    for k in seeds[1:]:
        runs[f"seed{k}"] = pr.rfb("rfb-G10-1.8umf", 10, 1.8, pr.RFB_END, a.quick, seed=k)
    runs["lab"] = pr.run_case("frames-lab", "rfb-reduced/Allrun", options + ["--frame", "lab"], a.quick)
    runs["np2"] = pr.run_case("frames-rotating-np2", "rfb-reduced/Allrun", options + ["--np", "2"], a.quick)
    folders = {k: results_cut(v, end, os.path.join(work, k)) for k, v in runs.items()}

    # the spread: every other seed against seed 1; per metric the largest difference sets the tolerance
    spread = {}
    for k in seeds[1:]:
        _, metrics = rfb_compare(folders["rotating"], folders[f"seed{k}"], os.path.join(out, f"seed{k}"))
        for m in metrics:
            if m["difference"] is None or m["tolerance"] is None:
                continue
            old = spread.get(m["name"])
            if old is None or abs(m["difference"]) > abs(old["difference"]):
                spread[m["name"]] = m
    tolerances = {}
    for m in spread.values():
        value = max(a.factor * abs(m["difference"]), m["tolerance"])
        if math.isfinite(value):  # else (too few samples for an error estimate) rfb-compare's own "auto"
            tolerances[m["name"]] = value
    tol_file = os.path.join(out, "tolerances.json")
    with open(tol_file + ".tmp", "w") as f:
        json.dump(tolerances, f, indent=1)
    os.replace(tol_file + ".tmp", tol_file)

    verdicts = {}
    for name in ("lab", "np2"):
        status, metrics = rfb_compare(folders["rotating"], folders[name], os.path.join(out, name), tol_file)
        verdicts[name] = {"holds": status == 0,
                          "metrics": {m["name"]: {"difference": m["difference"], "tolerance": m["tolerance"],
                                                  "verdict": m["verdict"]} for m in metrics}}
    summary = {"command": pr.command_line(sys.argv), "commit": pr.git_commit(),
               "date": pr.datetime.date.today().isoformat(), "end_s": end, "factor": a.factor, "quick": a.quick,
               "runs": {k: os.path.relpath(v, pr.ROOT) for k, v in runs.items()},
               "seeds": seeds, "seed_spread": {name: m["difference"] for name, m in spread.items()},
               "tolerances": tolerances,
               "comparisons": verdicts}
    path = os.path.join(out, "summary.json")
    with open(path + ".tmp", "w") as f:
        json.dump(summary, f, indent=1, default=float)
    os.replace(path + ".tmp", path)
    print()
    print("%-26s %12s %12s %12s %12s" % ("metric", "seed spread", "tolerance", "lab", "np2"))
    for key, tol in tolerances.items():
        row = [verdicts[n]["metrics"].get(key, {}) for n in ("lab", "np2")]
        print("%-26s %12.4g %12.4g %12s %12s" % (
            key, summary["seed_spread"][key], tol,
            *("%.4g %s" % (r.get("difference", np.nan), r.get("verdict", "?")) for r in row)))
    for name in ("lab", "np2"):
        print(f"{name} against rotating, 1 rank: {'holds' if verdicts[name]['holds'] else 'FAILS'}")
    if a.quick:
        print("quick mode: evaluated, not asserted")
        return 0
    return 0 if all(v["holds"] for v in verdicts.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
