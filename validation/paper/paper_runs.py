"""Shared by the figure scripts of validation/paper/: runs of the coupled cases (reused when
complete, so that the set can be made over several sittings), readers of their outputs, the
paper's numbers, and the machine-readable result of a figure.

A run is one case driver call into validation/run/paper/<name>/ (quick mode:
validation/run/paper-quick/<name>/); it counts as complete when its summary.txt exists (the
driver writes it last) and its options file matches; a run started with the same options that
stopped is continued from its last checkpoint (--resume, docs/checkpoints.md), else it is run
again from the start."""
import argparse
import csv
import datetime
import json
import math
import os
import signal
import subprocess
import sys

import numpy as np

from rfbcoating import checkpoint, runs
from rfbcoating.liggghts import read_dump
from rfbcoating.openfoam import coupling_value, read_field

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))

# Nakamura, Iwasaki & Watano (2006): mean circulation times of the text and Fig. 11/13
PAPER_CIRCULATION = {"RFB 10 G": 0.68, "FB": 2.43}
# bumped when the cases change what a run computes: older complete runs are then made again
RUN_VERSION = "issue7-3"
QUICK_END = 0.6
FB_END = 10.8  # s: the FB's spray opens at 0.8 s (run_fb_coupled.sh), 10 s of coating  # s: the quick mode's coupled runs (spray on at 0.3 s)


def run_folder(name, quick):
    return os.path.join(ROOT, "validation", "run", "paper-quick" if quick else "paper", name)


def run_case(name, driver, options, quick):
    """Run `driver` (path under cases/) with `options` into the run folder `name`, unless a
    complete run with the same options is there. Returns the folder."""
    folder = run_folder(name, quick)
    stamp = os.path.join(folder, "paper_run_options.json")
    if os.path.exists(os.path.join(folder, "summary.txt")) and os.path.exists(stamp):
        if json.load(open(stamp)) == options + [RUN_VERSION]:
            print(f"paper: {name}: complete, reused ({folder})", flush=True)
            return folder
    if os.path.exists(stamp):
        os.remove(stamp)  # a rerun that stops must not pass for a run with the old options
    command = [os.path.join(ROOT, "cases", driver)] + options + ["--run-dir", folder]
    # a run started with these options that stopped (killed, out of time) continues from its last
    # checkpoint (docs/checkpoints.md); the driver refuses it if its case files differ
    begun = os.path.join(folder, "paper_run_started.json")
    if (os.path.exists(begun) and json.load(open(begun)) == options + [RUN_VERSION]
            and os.path.exists(os.path.join(folder, "checkpoints", "latest"))):
        command.append("--resume")
    else:
        os.makedirs(folder, exist_ok=True)
        with open(begun + ".tmp", "w") as f:
            json.dump(options + [RUN_VERSION], f)
        os.replace(begun + ".tmp", begun)
    print("paper: " + " ".join(command), flush=True)
    started = datetime.datetime.now()
    process = subprocess.Popen(command, start_new_session=True)
    try:
        status = process.wait(timeout=PIECE_SECONDS)
    except subprocess.TimeoutExpired:
        stop_run(process, folder)
        try:
            where = "its checkpoint at t = %s s" % checkpoint.latest(folder)[0]
        except checkpoint.CheckpointError:
            where = "no checkpoint yet (it will start again)"
        print(f"paper: {name}: stopped after the piece of {PIECE_SECONDS / 60:g} min (--piece-minutes), at {where}; "
              "run the script again to continue it", flush=True)
        sys.exit(3)
    if status != 0:
        sys.exit(f"paper: the run {name} failed or stopped: see {folder}; run the script again to continue it "
                 "from its last checkpoint")
    with open(stamp + ".tmp", "w") as f:
        json.dump(options + [RUN_VERSION], f)
    os.replace(stamp + ".tmp", stamp)
    print(f"paper: {name} took {(datetime.datetime.now() - started).total_seconds():.0f} s", flush=True)
    return folder


def stop_run(process, folder):
    """Kill a driver started in its own session and every process of its case (the MPI ranks
    live in their launcher's daemon's session): the run continues later from its last checkpoint."""
    os.killpg(process.pid, signal.SIGKILL)
    subprocess.run(["pkill", "-KILL", "-f", "--", "-case " + folder], check=False)
    process.wait()


def rfb(name, G, multiple, end, quick, full=False, extra=()):
    options = ["--G", repr(G), "--umf-multiple", repr(multiple), "--end", repr(QUICK_END if quick else end)]
    return run_case(name, "rfb-paper/Allrun" if full else "rfb-reduced/Allrun", options + list(extra), quick)


def fb(quick):
    """The FB run of the figures: the reduced slice, 1.8 u_mf, 10 s of coating from 0.8 s; the quick
    run opens the spray at 0.2 s so that its 0.6 s hold some coating."""
    options = ["--reduced", "--umf-multiple", "1.8", "--end", repr(QUICK_END if quick else FB_END)]
    return run_case("fb-reduced-1.8umf", "fb-paper/Allrun", options + (["--coat-start", "0.2"] if quick else []), quick)


def coating(folder):
    """The coating CSV of a run as arrays, rows from the spray start on."""
    path = os.path.join(folder, "postProcessing", "coating.csv")
    if not os.path.exists(path):
        path = os.path.join(folder, "coating.csv")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    spray_on = case_value(folder, "sprayOn", 0.0)  # on the DEM clock (the fix's time column)
    if not rows:
        sys.exit(f"paper: {path}: no rows")
    data = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    keep = data["time"] > spray_on + 1e-9
    if not keep.any():
        sys.exit(f"paper: {folder}: the spray never opened (sprayOn {spray_on} s on the DEM clock is after the "
                 f"run's last row at {data['time'][-1]} s): run longer than --coat-start")
    return {k: v[keep] for k, v in data.items()}, spray_on


def case_value(folder, key, default=None):
    """A number of the run's constant/couplingProperties (the first numeric entry of that name),
    default when there is none."""
    value = coupling_value(folder, key)
    return default if value is None else value


def period(folder):
    """The vessel period 2 pi / omega, s; None for a bed that does not turn (the FB)."""
    omega = case_value(folder, "vesselOmega")
    return 2 * math.pi / omega if omega else None


def circulation_times(folder):
    """(exact per-step mean, paper's estimator summary) of a run (rfbcoating.runs)."""
    return runs.circulation_times(folder)


def coating_snapshots(folder):
    """(time since the spray start, C_m per particle) of every text dump of the run."""
    dt = case_value(folder, "demTimeStep")
    start = case_value(folder, "coatStart", 0.0)  # the first dump is the coupled run's start
    dumps = sorted((int(f.split("_")[1].split(".")[0]), f) for f in os.listdir(os.path.join(folder, "VTK-particles"))
                   if f.startswith("particles_") and f.endswith(".txt") and "final" not in f)
    out = []
    for step, name in dumps:
        t = (step - dumps[0][0]) * dt - start
        if t > 0:
            out.append((t, read_dump(os.path.join(folder, "VTK-particles", name))["f_spray[1]"]))
    return out


def operating_point(folder, t_from=0.5):
    """The bed at the run's operating point: drop over the fully fluidized value (the bed's weight in
    the centrifugal field, (1 - 0.4)(rho_p - rho_f) omega^2 (R^2 - 0.048^2) / 2, as plot_coupled.py),
    the largest share of the particles within 5 mm of the bag filter over the dumps, and the mean
    share of bubble cells (eps > 0.8) in the settled bed region r > 0.048 m over the write times."""
    import re
    omega = case_value(folder, "vesselOmega")
    weight = 0.6 * (1373 - 1.205) * omega ** 2 * (0.06 ** 2 - 0.048 ** 2) / 2
    rows = [l.split() for l in open(os.path.join(folder, "postProcessing", "pressureDrop.dat")) if not l.startswith("#")]
    t = np.array([float(r[0]) for r in rows]); dp = np.array([float(r[1]) for r in rows])
    near = []
    filter_radius = case_value(folder, "filterRadius")
    for step, name in sorted((int(f.split("_")[1].split(".")[0]), f) for f in os.listdir(os.path.join(folder, "VTK-particles"))
                             if f.startswith("particles_") and f.endswith(".txt") and "final" not in f):
        d = read_dump(os.path.join(folder, "VTK-particles", name))
        near.append(float(np.mean(np.hypot(d["x"], d["z"]) < filter_radius + 0.005)))
    centres = read_field(os.path.join(folder, "0", "C"))
    bed = [k for k, c in enumerate(centres) if math.hypot(c[0], c[2]) > 0.048]
    times = [d for d in os.listdir(folder) if re.fullmatch(r"[0-9.]+(e-?[0-9]+)?", d) and float(d) >= t_from
             and os.path.exists(os.path.join(folder, d, "voidage"))]
    share = [sum(1 for k in bed if e[k] > 0.8) / len(bed)
             for e in (read_field(os.path.join(folder, d, "voidage"), len(centres)) for d in times)]
    return {"drop_over_weight": float(dp[t >= t_from].mean() / weight), "near_filter_max": max(near),
            "bubble_share": float(np.mean(share)) if share else math.nan}


def git_commit():
    try:
        return subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True).stdout.strip() or "unknown"
    except OSError:
        return "unknown"


def command_line(argv):
    """The command that made a result, from the repository root."""
    return " ".join(["/usr/bin/python3", os.path.relpath(os.path.abspath(argv[0]), ROOT)] + argv[1:])


def item(name, value, passed, paper=None, note=""):
    return {"item": name, "value": value, "paper": paper, "pass": bool(passed), "note": note}


def out_dir(quick):
    d = os.path.join(ROOT, "validation", "run", "paper-quick") if quick else os.path.join(ROOT, "validation", "results", "paper")
    os.makedirs(d, exist_ok=True)
    return d


def write_result(figure, items, rows, header, quick, argv, runs):
    """figNN.json (the asserted items, pass/fail, with the command, commit and date) and figNN.csv
    (the numbers), written whole then renamed. Returns the exit status: in quick mode the items are
    evaluated but not asserted (a short run shows no trend), so only a failed run fails."""
    d = out_dir(quick)
    with open(os.path.join(d, figure + ".csv.tmp"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    os.replace(os.path.join(d, figure + ".csv.tmp"), os.path.join(d, figure + ".csv"))
    result = {"figure": figure, "quick": quick, "command": command_line(argv),
              "commit": git_commit(), "date": datetime.date.today().isoformat(),
              "runs": {k: os.path.relpath(v, ROOT) for k, v in runs.items()}, "items": items}
    with open(os.path.join(d, figure + ".json.tmp"), "w") as f:
        json.dump(result, f, indent=1)
    os.replace(os.path.join(d, figure + ".json.tmp"), os.path.join(d, figure + ".json"))
    for it in items:
        print(f"{figure}: {'PASS' if it['pass'] else 'FAIL'} {it['item']}: {it['value']}"
              + (f" (paper: {it['paper']})" if it["paper"] is not None else "") + (f"; {it['note']}" if it["note"] else ""))
    failed = [it for it in items if not it["pass"]]
    if quick:
        print(f"{figure}: quick mode: {len(items)} items evaluated, not asserted; wrote {d}")
        return 0
    print(f"{figure}: {len(items) - len(failed)} of {len(items)} items hold; wrote {d}")
    return 1 if failed else 0


RFB_END = 5.3  # s: the RFB runs of the figures, 5 s of coating from 0.3 s


def parser(doc, end=True):
    """The figure scripts' command line: --quick, --piece-minutes, and --end (the RFB runs' length)
    unless end=False."""
    p = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true",
                   help=f"runs of {QUICK_END} s into validation/run/paper-quick/: checks the pipeline, asserts nothing")
    if end:
        p.add_argument("--end", type=float, default=RFB_END, help="simulated time of the RFB runs, s (spray on at 0.3 s)")
    p.add_argument("--piece-minutes", type=float, action=_PieceMinutes, metavar="M",
                   help="stop a run after M minutes of wall time (exit 3): running the script again continues it "
                        "from its last checkpoint, so the set is made in pieces that fit a sitting (default: no limit)")
    return p


PIECE_SECONDS = None  # wall-time limit of one driver call (--piece-minutes), None: none


class _PieceMinutes(argparse.Action):
    def __call__(self, parser, namespace, value, option_string=None):
        global PIECE_SECONDS
        if not value > 0:
            parser.error("--piece-minutes must be > 0")
        PIECE_SECONDS = 60 * value
        setattr(namespace, self.dest, value)
