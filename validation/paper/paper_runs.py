"""Shared by the figure scripts of validation/paper/: runs of the coupled cases (reused when
complete, so that the set can be made over several sittings), readers of their outputs, the
paper's numbers, and the machine-readable result of a figure.

A run is one case driver call into validation/run/paper/<name>/ (quick mode:
validation/run/paper-quick/<name>/); it counts as complete when its summary.txt exists (the
driver writes it last) and its options file matches; a run started with the same options that
stopped is continued from its last checkpoint (--resume, docs/checkpoints.md), else it is run
again from the start."""
import argparse
import contextlib
import csv
import datetime
import fcntl
import json
import math
import os
import signal
import subprocess
import sys

import numpy as np

from rfbcoating import checkpoint, runs
from rfbcoating.bed_load import turning_load
from rfbcoating.trends import falls  # noqa: F401 (the figure scripts' pr.falls)
from rfbcoating.liggghts import read_dump
from rfbcoating.openfoam import coupling_value, read_field
from rfbcoating.results import save_figure  # noqa: F401 (the figure scripts' pr.save_figure)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))

# Nakamura, Iwasaki & Watano (2006): mean circulation times of the text and Fig. 11/13
PAPER_CIRCULATION = {"RFB 10 G": 0.68, "FB": 2.43}
RUN_VERSION = runs.RUN_VERSION  # older complete runs are made again (rfbcoating.runs)
QUICK_END = 0.6  # s: the quick mode's coupled runs (spray on at 0.3 s)
FB_END = 10.8  # s: the FB's spray opens at 0.8 s (run_fb_coupled.sh), 10 s of coating


def run_folder(name, quick):
    return os.path.join(ROOT, "validation", "run", "paper-quick" if quick else "paper", name)


@contextlib.contextmanager
def locked(path):
    """Hold an exclusive lock on the file `path` (made when missing): two figure scripts run side by
    side wait for each other's run or bed instead of writing into the same folder."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)


def run_case(name, driver, options, quick):
    """Run `driver` (path under cases/) with `options` into the run folder `name`, unless a
    complete run with the same options is there. Returns the folder. A script that wants a run
    another script is making waits for it (a lock beside the folder)."""
    with locked(run_folder(name, quick) + ".lock"):
        return _run_case(name, driver, options, quick)


def _run_case(name, driver, options, quick):
    folder = run_folder(name, quick)
    stamp = os.path.join(folder, "paper_run_options.json")
    if os.path.exists(os.path.join(folder, "summary.txt")) and os.path.exists(stamp):
        if json.load(open(stamp)) == options + [runs.run_version(options)]:
            print(f"paper: {name}: complete, reused ({folder})", flush=True)
            return folder
    if os.path.exists(stamp):
        os.remove(stamp)  # a rerun that stops must not pass for a run with the old options
    command = [os.path.join(ROOT, "cases", driver)] + options + ["--run-dir", folder]
    # a run started with these options that stopped (killed, out of time) continues from its last
    # checkpoint (docs/checkpoints.md); the driver refuses it if its case files differ
    begun = os.path.join(folder, "paper_run_started.json")
    if (os.path.exists(begun) and json.load(open(begun)) == options + [runs.run_version(options)]
            and os.path.exists(os.path.join(folder, "checkpoints", "latest"))):
        command.append("--resume")
    else:
        os.makedirs(folder, exist_ok=True)
        with open(begun + ".tmp", "w") as f:
            json.dump(options + [runs.run_version(options)], f)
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
        json.dump(options + [runs.run_version(options)], f)
    os.replace(stamp + ".tmp", stamp)
    print(f"paper: {name} took {(datetime.datetime.now() - started).total_seconds():.0f} s", flush=True)
    return folder


def stop_run(process, folder):
    """Kill a driver started in its own session and every process of its case (the MPI ranks
    live in their launcher's daemon's session): the run continues later from its last checkpoint."""
    os.killpg(process.pid, signal.SIGKILL)
    subprocess.run(["pkill", "-KILL", "-f", "--", "-case " + folder], check=False)
    process.wait()


def rfb(name, G, multiple, end, quick, full=False, extra=(), seed=1):
    """A coupled RFB run at G, u0 = multiple x u_mf. seed 1 starts from the driver's default bed;
    seed k > 1 from a bed spun up from initial velocities of seed k (seed_bed, made when missing),
    with the spray cone of the default bed, so that only the bed's realisation differs (the folder
    name gets -seed<k>)."""
    options = ["--G", repr(G), "--umf-multiple", repr(multiple), "--end", repr(QUICK_END if quick else end)]
    if seed != 1:
        if full:
            raise ValueError("seeds other than 1 are for the reduced slice")
        name += f"-seed{seed}"
        options += ["--restart", seed_bed(G, seed, quick), "--cone-height", default_cone_height(G)]
    return run_case(name, "rfb-paper/Allrun" if full else "rfb-reduced/Allrun", options + list(extra), quick)


def bed_folder(G, seed=1, quick=False):
    """The spun-up reduced bed's folder (rfbcoating.runs.reduced_bed_folder)."""
    return runs.reduced_bed_folder(G, seed, quick)


def seed_bed(G, seed, quick):
    """The restart of the reduced rotating-frame bed at G spun up from initial velocities of `seed`
    (cases/rfb-dem/Allrun --seed; 2 s of spin-up as the default bed, 0.5 s in quick mode), made
    when missing."""
    folder = bed_folder(G, seed, quick)
    spun_up(folder, G, ["--seed", str(seed), "--spinup", "0.5" if quick else "2.0"], f"the seed-{seed} bed")
    return os.path.join(folder, "bed_spunup.restart")


def spun_up(folder, G, options, what):
    """Spin the reduced rotating-frame bed at G up into `folder` (cases/rfb-dem/Allrun --coat 0 with
    `options`) unless its restart is there; under the folder's lock, the one the coupled drivers
    take for their default beds."""
    with locked(folder + ".lock"):
        if not os.path.exists(os.path.join(folder, "bed_spunup.restart")):
            command = [os.path.join(ROOT, "cases", "rfb-dem", "Allrun"), "--coat", "0", "--G", "%g" % G] + options + \
                      ["--run-dir", folder]
            print("paper: " + " ".join(command), flush=True)
            if subprocess.run(command).returncode != 0:
                sys.exit(f"paper: the spin-up of {what} at {G:g} G failed: see {folder}")


def default_cone_height(G):
    """The spray cone height the driver gives a run from the default bed at G (its packed inner
    radius, the measure of cases/common/run_rfb_coupled.sh), as text; the bed is spun up when
    missing."""
    from rfbcoating.bed import analyse_bed
    folder = bed_folder(G)
    spun_up(folder, G, [], "the default bed")
    dump = os.path.join(folder, "bed_spunup.dump")
    depth = float(dict(line.strip().split("=", 1) for line in open(os.path.join(folder, "run_info.txt"))
                       if "=" in line)["depth"])
    return "%.4f" % analyse_bed(dump, depth, 0.06, 0.001)["r_in"]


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


def text_dumps(folder):
    """[(DEM step, path)] of the run's text particle dumps (VTK-particles/particles_<step>.txt), in
    step order, without the final one."""
    d = os.path.join(folder, "VTK-particles")
    return sorted((int(f.split("_")[1].split(".")[0]), os.path.join(d, f)) for f in os.listdir(d)
                  if f.startswith("particles_") and f.endswith(".txt") and "final" not in f)


def coating_dumps(folder):
    """(time since the spray start, the dump's columns) of every text dump after the spray start."""
    dt = case_value(folder, "demTimeStep")
    start = case_value(folder, "coatStart", 0.0)  # the first dump is the coupled run's start
    dumps = text_dumps(folder)
    for step, path in dumps:
        t = (step - dumps[0][0]) * dt - start
        if t > 0:
            yield t, read_dump(path)


def coating_snapshots(folder):
    """(time since the spray start, C_m per particle) of every text dump of the run."""
    return [(t, d["f_spray[1]"]) for t, d in coating_dumps(folder)]


def operating_point(folder, t_from=0.5):
    """The bed at the run's operating point: drop over the fully fluidized value (the bed's weight in
    the centrifugal field, (1 - 0.4)(rho_p - rho_f) omega^2 (R^2 - 0.048^2) / 2, as plot_coupled.py),
    the largest share of the particles within 5 mm of the bag filter over the dumps, the mean
    share of bubble cells (eps > 0.8) in the settled bed region r > 0.048 m over the write times,
    and the drop over the load of the bed as it turns with the bed's lead over the vessel in m/s
    (rfbcoating.bed_load; NaN without dumps)."""
    import re
    omega = case_value(folder, "vesselOmega")
    weight = 0.6 * (1373 - 1.205) * omega ** 2 * (0.06 ** 2 - 0.048 ** 2) / 2
    rows = [l.split() for l in open(os.path.join(folder, "postProcessing", "pressureDrop.dat")) if not l.startswith("#")]
    t = np.array([float(r[0]) for r in rows]); dp = np.array([float(r[1]) for r in rows])
    near = []
    filter_radius = case_value(folder, "filterRadius")
    for _, path in text_dumps(folder):
        d = read_dump(path)
        near.append(float(np.mean(np.hypot(d["x"], d["z"]) < filter_radius + 0.005)))
    centres = read_field(os.path.join(folder, "0", "C"))
    bed = [k for k, c in enumerate(centres) if math.hypot(c[0], c[2]) > 0.048]
    times = [d for d in os.listdir(folder) if re.fullmatch(r"[0-9.]+(e-?[0-9]+)?", d) and float(d) >= t_from
             and os.path.exists(os.path.join(folder, d, "voidage"))]
    share = [sum(1 for k in bed if e[k] > 0.8) / len(bed)
             for e in (read_field(os.path.join(folder, d, "voidage"), len(centres)) for d in times)]
    drop = float(dp[t >= t_from].mean())
    # the bed turns faster than the vessel, and its load with it (rfbcoating.bed_load,
    # docs/verification-coupling.md): the same drop against the load of the bed as it turns
    load = turning_load(folder, runs.read_coupled_case(folder), omega, t_from)
    note = ("" if load is None else
            f"against the load of the bed as it turns ({load['full']:.0f} Pa, the bed {load['slip']:+.3f} m/s "
            f"ahead of the vessel): {drop / load['full']:.3f}")
    return {"drop_over_weight": drop / weight, "near_filter_max": max(near),
            "bubble_share": float(np.mean(share)) if share else math.nan, "turning_note": note,
            "drop_over_turning_load": drop / load["full"] if load else math.nan,
            "lead": load["slip"] if load else math.nan}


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


def write_study(folder, stem, header, rows, result, quick):
    """A study's STEM.csv (header, rows) and STEM.json (result, whose "items" are the compared
    statistics) in folder, each written whole then renamed; prints the items. Returns the exit
    status: 0 when all pass (always in quick mode: short runs show no trend), else 1."""
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, stem + ".csv.tmp"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    os.replace(os.path.join(folder, stem + ".csv.tmp"), os.path.join(folder, stem + ".csv"))
    with open(os.path.join(folder, stem + ".json.tmp"), "w") as f:
        json.dump(result, f, indent=1)
    os.replace(os.path.join(folder, stem + ".json.tmp"), os.path.join(folder, stem + ".json"))
    for it in result["items"]:
        print(f"{'PASS' if it['pass'] else 'FAIL'} {it['item']}: {it['value']}")
    if quick:
        print("quick mode: evaluated, not asserted")
        return 0
    return 0 if all(it["pass"] for it in result["items"]) else 1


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
              "commit": git_commit(), "date": datetime.date.today().isoformat(), "run_version": RUN_VERSION,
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


SEEDS = 3  # beds per operating point of the figures whose trends are asserted against the seed spread


def parser(doc, end=True, seeds=False):
    """The figure scripts' command line: --quick, --piece-minutes, --end (the RFB runs' length)
    unless end=False, and --seeds when seeds=True (default SEEDS, 1 in quick mode)."""
    p = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true",
                   help=f"runs of {QUICK_END} s into validation/run/paper-quick/: checks the pipeline, asserts nothing")
    if end:
        p.add_argument("--end", type=float, default=RFB_END, help="simulated time of the RFB runs, s (spray on at 0.3 s)")
    if seeds:
        p.add_argument("--seeds", type=_positive_int, default=None, metavar="N",
                       help=f"beds per operating point, seeds 1..N of the initial velocities (default {SEEDS}; "
                            "1 with --quick): the trends are asserted against their spread")
    p.add_argument("--piece-minutes", type=float, action=_PieceMinutes, metavar="M",
                   help="stop a run after M minutes of wall time (exit 3): running the script again continues it "
                        "from its last checkpoint, so the set is made in pieces that fit a sitting (default: no limit)")
    return p


def _positive_int(text):
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be a whole number >= 1, got '{text}'")
    return value


def seeds_of(args):
    """The seeds 1..N a figure runs (--seeds; SEEDS, or 1 with --quick)."""
    n = args.seeds if args.seeds is not None else (1 if args.quick else SEEDS)
    return list(range(1, n + 1))


PIECE_SECONDS = None  # wall-time limit of one driver call (--piece-minutes), None: none


class _PieceMinutes(argparse.Action):
    def __call__(self, parser, namespace, value, option_string=None):
        global PIECE_SECONDS
        if not value > 0:
            parser.error("--piece-minutes must be > 0")
        PIECE_SECONDS = 60 * value
        setattr(namespace, self.dest, value)
