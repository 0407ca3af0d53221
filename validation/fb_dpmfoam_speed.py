#!/usr/bin/python3
"""Wall time per simulated second of our cfdDemFoam + LIGGGHTS against stock DPMFoam on the same
FB slice (cases/fb-paper --reduced --ramp 0 / cases/fb-dpmfoam, 3529 particles, same settled
bed), serial and on 2 ranks, measured back to back in one session: four runs from t = 0 to --end,
timed from their progress lines (wall time at t = --from and at --end), so start-up (mesh,
injection, LIGGGHTS set-up) is left out. Writes speed.json to --out with the ratios and what else
was running (the load average and the other processes' CPU share before each run).

    validation/fb_dpmfoam_speed.py [--end 0.03] [--from 0.01] [--out validation/results/fb-dpmfoam]
"""
import argparse
import datetime
import json
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PROGRESS = re.compile(r"^progress: t = ([0-9.eE+-]+) s.*?wall ([0-9.]+) s")


def wall_between(log, t0, t1):
    pts = []
    with open(log) as f:
        for line in f:
            m = PROGRESS.match(line)
            if m:
                pts.append((float(m.group(1)), float(m.group(2))))
    def at(t):
        best = min(pts, key=lambda p: abs(p[0] - t))
        if abs(best[0] - t) > 2e-4:
            raise SystemExit("fb_dpmfoam_speed.py: %s has no progress line at t = %g s" % (log, t))
        return best
    a, b = at(t0), at(t1)
    return (b[1] - a[1]) / (b[0] - a[0]), b[0] - a[0]


def others():
    """Load average and the processes using CPU that this script did not start."""
    load = open("/proc/loadavg").read().split()[:3]
    ps = subprocess.run(["ps", "-eo", "pcpu,comm", "--sort=-pcpu"], capture_output=True, text=True).stdout.splitlines()[1:6]
    return {"loadavg": load, "top": [l.strip() for l in ps if l.strip() and float(l.split()[0]) > 5.0]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--end", type=float, default=0.03)
    ap.add_argument("--from", dest="t0", type=float, default=0.01)
    ap.add_argument("--out", default=os.path.join(ROOT, "validation", "results", "fb-dpmfoam"))
    ap.add_argument("--work", default=os.path.join(ROOT, "cases", "fb-dpmfoam", "run", "speed"))
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    runs = []
    for np_ in (1, 2):
        for solver in ("cfdDemFoam", "DPMFoam"):
            d = os.path.join(a.work, "%s-np%d" % (solver, np_))
            if solver == "cfdDemFoam":
                cmd = [os.path.join(ROOT, "cases", "fb-paper", "Allrun"), "--reduced", "--ramp", "0", "--end", str(a.end),
                       "--np", str(np_), "--run-dir", d]
                log = os.path.join(d, "log.cfdDemFoam")
            else:
                cmd = [os.path.join(ROOT, "cases", "fb-dpmfoam", "Allrun"), "--end", str(a.end), "--write", str(a.end), "--np", str(np_),
                       "--run-dir", d, "--no-post"]
                log = os.path.join(d, "progress-0.txt")
            before = others()
            print("fb_dpmfoam_speed.py: %s" % " ".join(cmd), flush=True)
            r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            if r.returncode != 0:
                sys.exit("fb_dpmfoam_speed.py: %s failed (%d): %s" % (cmd[0], r.returncode, r.stderr[-2000:]))
            per_s, span = wall_between(log, a.t0, a.end)
            runs.append({"solver": solver, "np": np_, "wall_per_simulated_s": per_s, "window_s": [a.t0, a.t0 + span],
                         "before": before, "command": " ".join(os.path.relpath(c, ROOT) if c.startswith(ROOT) else c for c in cmd)})
            print("  %s np %d: %.0f s of wall time per simulated s" % (solver, np_, per_s), flush=True)
    get = lambda s, n: next(r["wall_per_simulated_s"] for r in runs if r["solver"] == s and r["np"] == n)
    out = {"date": datetime.datetime.utcnow().strftime("%Y-%m-%dT%H:%MZ"),
           "commit": subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip(),
           "machine": "%d cores" % os.cpu_count(), "runs": runs,
           "ratio_dpmfoam_over_ours": {"np1": get("DPMFoam", 1) / get("cfdDemFoam", 1), "np2": get("DPMFoam", 2) / get("cfdDemFoam", 2)},
           "speedup_2_ranks": {"cfdDemFoam": get("cfdDemFoam", 1) / get("cfdDemFoam", 2), "DPMFoam": get("DPMFoam", 1) / get("DPMFoam", 2)}}
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "speed.json"), "w") as f:
        json.dump(out, f, indent=1)
    print(json.dumps({k: out[k] for k in ("ratio_dpmfoam_over_ours", "speedup_2_ranks")}, indent=1))


if __name__ == "__main__":
    main()
