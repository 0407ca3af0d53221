#!/usr/bin/python3
"""Ours (cfdDemFoam + LIGGGHTS, cases/fb-paper --reduced) against stock DPMFoam (cases/fb-dpmfoam)
on the FB slice: both runs' coating counted the same way from their particle positions
(cases/fb-dpmfoam/post.py, every 1.5 ms, the same spray start), on their common time window, then
rfb-compare ours DPMFoam. Writes to --out: ours/ and dpmfoam/ (rfb-results/1, thinned), compare/
(rfb-compare's report.md and plots), stamp.json (commands, commit, date) and summary.json; with
spread runs, compare-within-spread/: the same comparison with each metric's tolerance the largest
difference between two runs of one solver (spread_tolerances.json); and the
never-coated tail of every run: NAME.first_entries.csv (post.py --first-entries), tail.csv (all
runs), tail_summary.csv (per run: where the never-coated particles are, the tail's e-folding
times) and tail.png (the never-coated share against time, the first entries per 0.25 s).

    validation/fb_dpmfoam_compare.py [--ours RUN] [--dpmfoam RUN] [--coat-start T] [--out DIR] [--spread RUN2[,RUN3...]]
                                     [--dpmfoam-spread RUN2[,RUN3...]]
    validation/fb_dpmfoam_compare.py --quick     # 40-step runs of both, the pipeline only (ctest);
                                                 # its spreads: each run against itself, which must agree

--spread RUN2[,RUN3...]: more runs of ours that differ from --ours only in the last bits (e.g. on
2 or 3 ranks instead of 1) or in the seed of the settled bed (cases/fb-paper/Allrun --seed N),
each post-processed the same way into spread/oursK and compared with --ours by rfb-compare (spread/compareK/, K = 2, 3, ...): the chaotic spread of one solver, against
which the two solvers' differences are read (a bed that differs in the last bit differs in detail).
--dpmfoam-spread RUN2[,RUN3...]: the same for DPMFoam (e.g. serial against --dpmfoam's 2 ranks, or
from the bed of another seed: Allrun --settle-dir ../fb-paper/run/settle-reduced-S2):
spread/dpmfoamK and spread/dpmfoam-compareK/ (--dpmfoam against run K).

The runs themselves (full mode; each made when missing, DPMFoam resumable in pieces):
    cases/fb-paper/Allrun --reduced --ramp 0 --coat-start 0.8 --dump-every 100 --end 4 --run-dir RUN
    cases/fb-dpmfoam/Allrun --end T --run-dir RUN   [then --resume --end T2 ...]
"""
import argparse
import datetime
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

from rfbcoating.runs import build_bin
from rfbcoating.results import save_figure

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASE = os.path.join(ROOT, "cases", "fb-dpmfoam")
PY = "/usr/bin/python3"


def sh(cmd, **kw):
    print("fb_dpmfoam_compare.py: " + " ".join(cmd), flush=True)
    r = subprocess.run(cmd, **kw)
    return r.returncode


def env():
    e = dict(os.environ)
    e["PYTHONPATH"] = os.path.join(ROOT, "python") + (":" + e["PYTHONPATH"] if e.get("PYTHONPATH") else "")
    return e


def last_sample_time(run, liggghts):
    out = subprocess.run([PY, "-c", "import sys; sys.argv=['post.py']; import post; "
                          "t=(post.liggghts_samples(%r, 0.5)[0] if %r else post.dpmfoam_samples(%r)[0]); print(t[-1])"
                          % (run, liggghts, run)], capture_output=True, text=True, cwd=CASE, env=env())
    if out.returncode != 0:
        sys.exit("fb_dpmfoam_compare.py: cannot read the samples of %s: %s" % (run, out.stderr[-500:]))
    return float(out.stdout.split()[-1])


def spread_tolerances(metrics_files):
    """Metric name -> the largest |difference| that rfb-compare found between two runs of one
    solver (its metrics.json files); metrics that were n/a in all of them are left out (auto)."""
    largest = {}
    for path in metrics_files:
        with open(path) as f:
            for m in json.load(f)["metrics"]:
                if m.get("difference") is not None:
                    largest[m["name"]] = max(largest.get(m["name"], 0.0), abs(float(m["difference"])))
    return largest


def efolding(boundaries, t0, t1):
    """(t1 - t0) / ln(n(t0) / n(t1)) of the never-coated share n at window boundaries {t: n};
    None when either time is not a boundary or the share did not fall."""
    n0, n1 = (next((n for t, n in boundaries.items() if abs(t - u) < 1e-6), None) for u in (t0, t1))
    if n0 is None or n1 is None or not (n0 > n1 > 0):
        return None
    return (t1 - t0) / math.log(n0 / n1)


def tail_report(out, runs, coat):
    """The never-coated tail of every run: tail.csv (each run's first entries into the zone and
    where the bubbles rise, per window; post.py --first-entries), tail_summary.csv (per run: the
    share never coated at the end, where those particles are, the largest still share of a window,
    the tail's e-folding time over 0.5-1.0 s and from 1.0 s of coating to the end) and tail.png
    (the never-coated share against time, and the first entries per window)."""
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows, summary, fig = [], [], plt.figure(figsize=(10, 4))
    ax1, ax2 = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    for name, run in runs:
        label = "%s (%s)" % (name, os.path.basename(run))
        c = np.genfromtxt(os.path.join(out, name, "coating.csv"), delimiter=",", names=True, ndmin=1)
        style = "-" if "dpmfoam" in name else "--"
        ax1.semilogy(c["time"], np.maximum(c["never_coated"], 1e-4), style, label=label)
        with open(os.path.join(out, name + ".first_entries.csv")) as f:
            lines = [line for line in f.read().split("\n") if line]
        rows += ["%s,%s,%s" % (name, run, line) for line in lines[1:]]
        boundaries = {}
        if len(lines) > 1:
            fe = np.genfromtxt(lines, delimiter=",", names=True, ndmin=1)
            ax2.step(np.append(fe["t_start"], fe["t_end"][-1]), np.append(fe["first_entries"], fe["first_entries"][-1]),
                     where="post", linestyle=style, label=label)
            boundaries = dict(zip(np.append(fe["t_start"], fe["t_end"][-1]),
                                  np.append(fe["never_coated_start"], fe["never_coated_end"][-1])))
        with open(os.path.join(out, name + ".summary.json")) as f:
            info = json.load(f)
        end = max(boundaries) if boundaries else None
        fmt = lambda v: "" if v is None else "%.6g" % v
        summary.append(",".join([name, run] + [fmt(v) for v in (
            info["never_coated_end"], info.get("never_coated_outer_share"), info.get("outer_share"),
            info.get("still_share_max"), efolding(boundaries, coat + 0.5, coat + 1.0),
            efolding(boundaries, coat + 1.0, end) if end is not None else None)]))
    ax1.set_xlabel("t (s, gas clock)")
    ax1.set_ylabel("never coated (share of the bed)")
    ax1.grid(True, which="both", alpha=0.3)
    ax1.legend(fontsize=7)
    ax2.set_xlabel("t (s)")
    ax2.set_ylabel("first entries into the spray zone per window")
    ax2.grid(True, alpha=0.3)
    fig.tight_layout()
    save_figure(fig, os.path.join(out, "tail.png"), dpi=110)
    plt.close(fig)
    with open(os.path.join(out, "tail.csv.tmp"), "w") as f:
        f.write("name,run,t_start,t_end,first_entries,zone_samples,rising_samples,rising_mean_x,rising_share_right,"
                "never_coated_start,never_coated_end,still_share\n")
        f.write("".join(r + "\n" for r in rows))
    os.replace(os.path.join(out, "tail.csv.tmp"), os.path.join(out, "tail.csv"))
    with open(os.path.join(out, "tail_summary.csv.tmp"), "w") as f:
        f.write("name,run,never_coated_end,never_coated_outer_share,outer_share,still_share_max,"
                "efolding_0.5_1.0,efolding_1.0_end\n")
        f.write("".join(r + "\n" for r in summary))
    os.replace(os.path.join(out, "tail_summary.csv.tmp"), os.path.join(out, "tail_summary.csv"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ours", default=os.path.join(CASE, "run", "ours-4s"))
    ap.add_argument("--dpmfoam", default=os.path.join(CASE, "run", "fb-1.8umf"))
    ap.add_argument("--coat-start", type=float, default=None, help="common spray start, s on the gas clock "
                    "(default 0.8, the cases' own; quick: 0)")
    ap.add_argument("--until", type=float, help="end of the common window (default: the shorter run's end)")
    ap.add_argument("--out", default=None, help="default validation/results/fb-dpmfoam (quick: a temporary folder)")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--spread", metavar="RUN2[,RUN3...]", help="more runs of ours (last-bit or seed differences): their spread")
    ap.add_argument("--dpmfoam-spread", metavar="RUN2[,RUN3...]", help="more runs of DPMFoam (last-bit or seed differences): its spread")
    a = ap.parse_args()
    work = None
    if a.quick:
        work = tempfile.mkdtemp(prefix="fb-dpmfoam-compare-")
        a.ours, a.dpmfoam = os.path.join(work, "ours"), os.path.join(work, "dpmfoam")
        a.out = a.out or os.path.join(work, "out")
        coat = 0.0 if a.coat_start is None else a.coat_start
        if sh([os.path.join(ROOT, "cases", "fb-paper", "Allrun"), "--reduced", "--ramp", "0", "--coat-start", "0",
               "--dump-every", "100", "--end", "0.006", "--run-dir", a.ours], env=env()) != 0:
            sys.exit("fb_dpmfoam_compare.py: our quick run failed")
        if sh([os.path.join(CASE, "Allrun"), "--end", "0.006", "--write", "0.006", "--sample", "5", "--run-dir", a.dpmfoam,
                "--coat-start", "0", "--no-post"],
              env=env()) != 0:
            sys.exit("fb_dpmfoam_compare.py: the DPMFoam quick run failed")
        a.spread = a.spread or a.ours  # the spread pipeline on a run against itself: every metric must hold
        a.dpmfoam_spread = a.dpmfoam_spread or a.dpmfoam
    else:
        a.out = a.out or os.path.join(ROOT, "validation", "results", "fb-dpmfoam")
        coat = 0.8 if a.coat_start is None else a.coat_start
        for run, what in ((a.ours, "cases/fb-paper/Allrun --reduced --ramp 0 --coat-start 0.8 --dump-every 100 --end 4 --run-dir"),
                          (a.dpmfoam, "cases/fb-dpmfoam/Allrun --run-dir")):
            if not os.path.isdir(run):
                sys.exit("fb_dpmfoam_compare.py: no run %s: make it with %s %s" % (run, what, run))
    # post.py runs in the case folder: the runs by absolute path
    a.ours, a.dpmfoam = os.path.abspath(a.ours), os.path.abspath(a.dpmfoam)
    spread = [os.path.abspath(run) for run in a.spread.split(",")] if a.spread else []
    dpm_spread = [os.path.abspath(run) for run in a.dpmfoam_spread.split(",")] if a.dpmfoam_spread else []
    for option, runs in (("--spread", spread), ("--dpmfoam-spread", dpm_spread)):
        for run in runs:
            if not os.path.isdir(run):
                sys.exit("fb_dpmfoam_compare.py: option %s: no run %s" % (option, run))
    until = a.until or min(last_sample_time(a.ours, True), last_sample_time(a.dpmfoam, False),
                           *[last_sample_time(run, True) for run in spread],
                           *[last_sample_time(run, False) for run in dpm_spread])
    os.makedirs(a.out, exist_ok=True)
    cm_every = max(0.05, round(until / 10, 2))
    runs_to_post = [(a.ours, "ours", ["--liggghts"]), (a.dpmfoam, "dpmfoam", [])]
    for k, run in enumerate(spread, 2):
        runs_to_post.append((run, os.path.join("spread", "ours%d" % k), ["--liggghts"]))
    for k, run in enumerate(dpm_spread, 2):
        runs_to_post.append((run, os.path.join("spread", "dpmfoam%d" % k), []))
    for run, name, flag in runs_to_post:
        if sh([PY, os.path.join(CASE, "post.py"), run] + flag + ["--coat-start", repr(coat), "--until", repr(until),
              "--cm-every", repr(cm_every), "--out", os.path.join(a.out, name),
              "--first-entries", os.path.join(a.out, name + ".first_entries.csv"),
              "--window", "0.002" if a.quick else "0.25"],
              env=env(), stdout=subprocess.DEVNULL) != 0:
            sys.exit("fb_dpmfoam_compare.py: post.py failed on %s" % run)
    tail_report(a.out, [(name, os.path.relpath(run, ROOT)) for run, name, _ in runs_to_post], coat)
    if a.quick:  # every run has its windows, and a spread run that is the run itself has the same ones
        def windows(name):
            with open(os.path.join(a.out, name + ".first_entries.csv")) as f:
                return f.read().split("\n")[1:]
        for first, name, k in ((a.ours, "ours", 2), (a.dpmfoam, "dpmfoam", 2)):
            if not [w for w in windows(name) if w]:
                sys.exit("fb_dpmfoam_compare.py: quick: no first-entry windows for %s" % name)
            other = os.path.join("spread", "%s%d" % (name, k))
            if os.path.exists(os.path.join(a.out, other + ".first_entries.csv")) and windows(other) != windows(name):
                sys.exit("fb_dpmfoam_compare.py: quick: the first entries of %s differ from the same run's %s" % (other, name))
    def compare(first, second, out, *extra):
        """rfb-compare of two result folders of --out, run inside it: its reports name the
        folders as they lie there (ours, spread/ours2), not by this machine's paths"""
        return sh([os.path.join(os.path.abspath(build_bin()), "rfb-compare"), first, second, "--out", out, *extra],
                  env=env(), cwd=a.out)

    status = compare("ours", "dpmfoam", "compare")
    if status not in (0, 1):
        sys.exit("fb_dpmfoam_compare.py: rfb-compare failed (%d)" % status)
    spread_status, dpm_spread_status = [], []
    for first, runs, name, label, statuses in ((a.ours, spread, "ours", "compare", spread_status),
                                               (a.dpmfoam, dpm_spread, "dpmfoam", "dpmfoam-compare", dpm_spread_status)):
        for k, run in enumerate(runs, 2):
            statuses.append(compare(name, os.path.join("spread", "%s%d" % (name, k)),
                                    os.path.join("spread", "%s%d" % (label, k))))
            if statuses[-1] not in (0, 1):
                sys.exit("fb_dpmfoam_compare.py: rfb-compare of the spread run %s failed (%d)" % (run, statuses[-1]))
            if a.quick and run == first and statuses[-1] != 0:
                sys.exit("fb_dpmfoam_compare.py: the quick run %s against itself differs (rfb-compare exit %d)"
                         % (run, statuses[-1]))
    spread_tolerance_status = None
    within = [os.path.join(a.out, "spread", "%s%d" % (label, k), "metrics.json")
              for label, runs in (("compare", spread), ("dpmfoam-compare", dpm_spread)) for k in range(2, 2 + len(runs))]
    if within:
        # the solvers against each other within the spread of one solver: each metric's tolerance
        # is the largest difference between two runs of one solver (spread_tolerances.json)
        tolerances = spread_tolerances(within)
        if a.quick and (not tolerances or any(tolerances.values())):  # each spread run is the run itself
            sys.exit("fb_dpmfoam_compare.py: quick: a run against itself must give zero tolerances, got %s" % tolerances)
        with open(os.path.join(a.out, "spread_tolerances.json"), "w") as f:
            json.dump(tolerances, f, indent=1, sort_keys=True)
        spread_tolerance_status = compare("ours", "dpmfoam", "compare-within-spread",
                                          "--tolerances", "spread_tolerances.json")
        if spread_tolerance_status not in (0, 1):
            sys.exit("fb_dpmfoam_compare.py: rfb-compare with the spread's tolerances failed (%d)" % spread_tolerance_status)
    summaries = {}
    for name in ("ours", "dpmfoam"):
        with open(os.path.join(a.out, name + ".summary.json")) as f:
            summaries[name] = json.load(f)
    stamp = {"date": datetime.datetime.utcnow().strftime("%Y-%m-%dT%H:%MZ"),
             "commit": subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip(),
             "command": " ".join(["validation/fb_dpmfoam_compare.py"] + sys.argv[1:]),
             "ours_run": os.path.relpath(a.ours, ROOT), "dpmfoam_run": os.path.relpath(a.dpmfoam, ROOT),
             "window_s": [0.0, until], "coating_start_s": coat, "rfb_compare_exit": status,
             "within_spread_rfb_compare_exit": spread_tolerance_status}
    if spread:
        stamp.update({"spread_runs": [os.path.relpath(run, ROOT) for run in spread], "spread_rfb_compare_exit": spread_status})
    if dpm_spread:
        stamp.update({"dpmfoam_spread_runs": [os.path.relpath(run, ROOT) for run in dpm_spread],
                      "dpmfoam_spread_rfb_compare_exit": dpm_spread_status})
    with open(os.path.join(a.out, "stamp.json"), "w") as f:
        json.dump(stamp, f, indent=1)
    print("fb_dpmfoam_compare.py: report %s (rfb-compare exit %d: %s)" % (
        os.path.join(a.out, "compare", "report.md"), status, "all hold" if status == 0 else "some metrics differ"))
    if work:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
