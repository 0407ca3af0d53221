#!/usr/bin/python3
"""DEM benchmarks of the paper's contact law and of fix rotating/frame, as plots.

Runs the benchmark gtests of rfbLiggghtsTests (ContactLaw.*, the frame convergence study) with
RFB_BENCHMARK_OUT set, so that they write their points as CSV, and plots them:
  wall_restitution.png   sphere-wall restitution against the input e (Chung & Ooi test 2)
  oblique_wall.png       tangential restitution beta and rebound spin against incidence,
  oblique_pair.png       sphere-wall and two equal spheres (Chung & Ooi tests 3 and 5 for the
                         linear law): LIGGGHTS at dt/20 and at the paper's step over Walton's
                         sliding branch, the closed-form sticking value and the continuous-law
                         reference
  overlap.png            maximum overlap against speed: LIGGGHTS, the damped oscillator, eq. 18
  frame_convergence.png  the same collision in the frame and in the lab, difference against dt
The tests assert the tolerances; this script only reruns them and draws (it fails when a test
fails). References and measured values: docs/verification-dem.md.

--quick writes into the build folder with a coarser incidence sweep (the ctest of label
validation); the default writes the committed results, validation/results/dem_benchmarks/.
"""
import argparse
import csv
import datetime
import json
import os
import subprocess
import sys

import matplotlib

from rfbcoating.runs import build_bin
from rfbcoating.results import save_figure

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
RESULTS = os.path.join(ROOT, "validation", "results", "dem_benchmarks")
FILTER = "ContactLaw.*:FixRotatingFrame.oblique_collision*"


def read(folder, name):
    with open(os.path.join(folder, name)) as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def save(fig, folder, name):
    fig.tight_layout()
    save_figure(fig, os.path.join(folder, name), dpi=110)
    plt.close(fig)


def plot_restitution(folder):
    c = read(folder, "wall_restitution.csv")
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot([0, 1], [0, 1], "k-", lw=1, label="input e (analytic)")
    ax.plot(c["e_input"], c["e_fine"], "o", label="LIGGGHTS, dt/20")
    low = [m - lo for m, lo in zip(c["e_paper_dt_mean"], c["e_paper_dt_min"])]
    high = [hi - m for m, hi in zip(c["e_paper_dt_mean"], c["e_paper_dt_max"])]
    ax.errorbar(c["e_input"], c["e_paper_dt_mean"], yerr=[low, high], fmt="s", ms=3, capsize=2,
                label="LIGGGHTS, paper dt (mean, range of 10 phases)")
    ax.set_xlabel("input restitution e")
    ax.set_ylabel("measured restitution")
    ax.set_title("sphere-wall normal impact")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, folder, "wall_restitution.png")


def plot_oblique(folder, name, title):
    c = read(folder, name + ".csv")
    angle = c["incidence_deg"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    a.plot(angle, c["beta_reference"], "k-", lw=1, label="continuous law (reference)")
    sliding = [(t, v) for t, v in zip(angle, c["beta_sliding"]) if v <= 1.0]
    a.plot([t for t, _ in sliding], [v for _, v in sliding], "r--", lw=1, label="Walton, gross sliding")
    a.axhline(c["beta_sticking"][0], color="b", ls=":", lw=1, label="closed form, sticking")
    a.plot(angle, c["beta_fine"], "o", ms=4, label="LIGGGHTS, dt/20")
    a.plot(angle, c["beta_paper_dt"], "x", ms=4, label="LIGGGHTS, paper dt (phase mean)")
    a.set_xlabel("incidence angle [deg]")
    a.set_ylabel("tangential restitution beta = -u'/u")
    a.grid(alpha=0.3)
    a.legend(fontsize=7)
    b.plot(angle, c["spin_reference"], "k-", lw=1, label="continuous law (reference)")
    b.axhline(c["spin_sliding"][0], color="r", ls="--", lw=1, label="Walton, gross sliding")
    b.plot(angle, c["spin_fine"], "o", ms=4, label="LIGGGHTS, dt/20")
    b.plot(angle, c["spin_paper_dt"], "x", ms=4, label="LIGGGHTS, paper dt (phase mean)")
    b.set_xlabel("incidence angle [deg]")
    b.set_ylabel("rebound spin a omega' / V_n")
    b.grid(alpha=0.3)
    b.legend(fontsize=7)
    fig.suptitle(title)
    save(fig, folder, name + ".png")


def plot_overlap(folder):
    c = read(folder, "overlap.csv")
    fig, ax = plt.subplots(figsize=(5, 4))
    for key, label, style in [("wall", "sphere-wall", "C0"), ("pair", "two spheres", "C1")]:
        ax.plot(c["speed"], c[key + "_eq18"], style + "--", lw=1, label=label + ": eq. 18 (undamped)")
        ax.plot(c["speed"], c[key + "_damped"], style + "-", lw=1, label=label + ": damped oscillator")
        ax.plot(c["speed"], c[key + "_fine"], style + "o", ms=4, label=label + ": LIGGGHTS, dt/20")
    ax.axvline(4.85, color="grey", lw=0.8)
    ax.set_xlabel("impact speed [m/s]")
    ax.set_ylabel("maximum overlap delta/d")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    save(fig, folder, "overlap.png")


def plot_frame(folder):
    c = read(folder, "frame_convergence.csv")
    dt = c["dt"]
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.loglog(dt, c["velocity_normal_perp_axis"], "o-", label="frame - lab, n perpendicular to omega")
    ax.loglog(dt, c["velocity_normal_tilted"], "s-", label="frame - lab, n . omega/|omega| = 0.34")
    ax.loglog(dt, c["velocity_against_fine_lab"], "^-", label="frame against lab at T/1280 (integrator)")
    first = c["velocity_normal_perp_axis"][0]
    ax.loglog(dt, [first * (t / dt[0]) for t in dt], "k:", lw=1, label="slope 1")
    ax.loglog(dt, [first * (t / dt[0]) ** 2 for t in dt], "k--", lw=1, label="slope 2")
    ax.set_xlabel("dt [s]")
    ax.set_ylabel("velocity difference / |V_rel|")
    ax.set_title("oblique collision at 40 G, frame vs lab")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    save(fig, folder, "frame_convergence.png")


def git_commit():
    try:
        return subprocess.check_output(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], text=True).strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="coarser sweep, output in the build folder")
    ap.add_argument("--tests", default=None,
                    help="rfbLiggghtsTests executable (default: $RFB_BIN/rfbLiggghtsTests, else build/bin/)")
    ap.add_argument("--out", default=None, help="output folder (default: %s, or build/validation/"
                    "dem_benchmarks with --quick)" % os.path.relpath(RESULTS, ROOT))
    args = ap.parse_args()
    tests = args.tests or os.path.join(build_bin(), "rfbLiggghtsTests")
    if not os.access(tests, os.X_OK):
        ap.error("no executable %s (build the target rfbLiggghtsTests, or give --tests)" % tests)
    out = os.path.abspath(args.out or (os.path.join(os.path.dirname(os.path.dirname(tests)), "validation", "dem_benchmarks")
                                       if args.quick else RESULTS))
    os.makedirs(out, exist_ok=True)
    env = dict(os.environ, RFB_BENCHMARK_OUT=out)
    if args.quick:
        env["RFB_BENCHMARK_QUICK"] = "1"
    command = [tests, "--gtest_filter=" + FILTER]
    run = subprocess.run(command, env=env, capture_output=True, text=True)
    measured = [line for line in run.stdout.splitlines() if line.startswith("[ measured ]")]
    with open(os.path.join(out, "measured.txt"), "w") as f:
        f.write("\n".join(measured) + "\n")
    if run.returncode != 0:
        sys.stdout.write(run.stdout[-4000:])
        sys.exit("dem_benchmarks: the benchmark tests failed (exit %d)" % run.returncode)
    plot_restitution(out)
    plot_oblique(out, "oblique_wall", "sphere-wall oblique impact, |V| = 0.2 m/s, mu = muPW")
    plot_oblique(out, "oblique_pair", "two equal spheres, oblique impact, |V| = 0.01 m/s, mu = muPP")
    plot_overlap(out)
    plot_frame(out)
    info = {"command": " ".join(["/usr/bin/python3", "validation/dem_benchmarks.py"] + (["--quick"] if args.quick else [])),
            "tests": " ".join([os.path.relpath(tests, ROOT)] + command[1:]), "commit": git_commit(),
            "date": datetime.date.today().isoformat(), "quick": args.quick, "measured": measured}
    with open(os.path.join(out, "dem_benchmarks.json"), "w") as f:
        json.dump(info, f, indent=1)
    print("dem_benchmarks: tests passed; plots and CSV in %s" % out)


if __name__ == "__main__":
    main()
