#!/usr/bin/python3
"""Cv beyond the simulated time: predict Cv(t) of a long coating run from the stationary part of a
short one, with an uncertainty band, and check the prediction against a long run.

Model (renewal theory). Once the bed is stationary, each particle's coating mass is a renewal-
reward process: passes through the spray zone at circulation intervals T, a dose D per pass. For
such a process the mean grows as t mu_D / mu_T and the variance as t Var(D - (mu_D/mu_T) T) / mu_T,
so Cv(t)^2 = A / t at long times, A = mu_T Var(D - (mu_D/mu_T) T) / mu_D^2, the correlation of D
and T included. The start (every C_m zero, the first entry delayed) shifts the time:
    Cv(t)^2 = A / (t + t0).
A and t0 are fitted on the short run's Cv(t) over coating times [w, end of the short run] for
several window starts w (samples every 0.05 s, about half a circulation time, so that they are
not one correlated sample); the band is the 2.5-97.5 % range of the prediction over the fits'
covariances, joined over the windows, and widened to +-2 noise floors of Cv: the run-to-run spread
of Cv(t) that validation/work_precision.py measured over three seeds (a single run of a chaotic bed
is one draw; the fits' covariance knows nothing of that). A of the fit is compared with A from the tracked
particles' passes (rfbcoating.circulation), the renewal theory's own value.

Default check: the committed 5 s run of Fig. 9 at 1.8 u_mf (validation/results/paper/fig09.csv,
seed 1) predicted from (a) its own first 1.5 s of coating and (b) an independent run of the same
case made here (cases/rfb-reduced, 1.8 s, made when missing) from another bed, seed 2 of the
figures' beds (validation/paper/paper_runs.seed_bed), with the same spray cone: a run from the
same bed would repeat the long run's first 1.8 s to the bit. Asserted: Cv at 5 s within 10 % of the long
run's, for (b). Results: validation/results/cv_prediction/ (CSV, JSON with the command, commit and
date, PNG).

  validation/cv_prediction.py [--quick] [--short-run DIR] [--until 1.5] [--to 5]

--quick (ctest, label validation): (a) only, no run."""
import argparse
import csv
import datetime
import json
import math
import os
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.optimize import curve_fit  # noqa: E402

from rfbcoating import circulation, results, runs  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, ".."))
LONG = os.path.join(ROOT, "validation", "results", "paper", "fig09.csv")
SHORT_RUN = os.path.join(ROOT, "validation", "run", "cv-prediction", "rfb-G10-1.8umf-1.8s-seed2")
WINDOWS = (0.3, 0.5, 0.75)  # s of coating: where the fits start
SPACING = 0.05  # s between the fitted samples
TOLERANCE = 0.10  # relative, Cv at the end of the long run


def model(t, a, t0):
    return np.sqrt(a / (t + t0))


def long_series():
    # seed 1 (the driver's default bed; the file has a seed column since Fig. 9 runs several)
    rows = [r for r in csv.DictReader(open(LONG)) if r["u0_over_umf"] == "1.8" and r.get("seed", "1") == "1"]
    if not rows:
        sys.exit(f"cv_prediction.py: {LONG}: no rows of u0_over_umf 1.8")
    return np.array([float(r["time"]) for r in rows]), np.array([float(r["cv"]) for r in rows])


def short_run(folder):
    """(coating time, Cv) of a coupled run's results, made when missing or made by an older solver
    (rfbcoating.runs.RUN_VERSION; the driver's defaults from the seed-2 bed with the default bed's
    cone). A folder given with --short-run that has no stamp is used as it is."""
    stamp = os.path.join(folder, "cv_prediction_run_version.json")
    made = json.load(open(stamp)) if os.path.exists(stamp) else None
    if (folder == SHORT_RUN and made != runs.RUN_VERSION) or not os.path.exists(os.path.join(folder, "summary.txt")):
        from paper import paper_runs as pr
        if os.path.exists(stamp):
            os.remove(stamp)
        print(f"cv_prediction: making the short run {folder} (cases/rfb-reduced, 1.8 s, seed-2 bed)", flush=True)
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "driver.log"), "w") as log:
            r = subprocess.run([os.path.join(ROOT, "cases", "rfb-reduced", "Allrun"), "--end", "1.8",
                                "--restart", pr.seed_bed(10, 2, False), "--cone-height", pr.default_cone_height(10),
                                "--run-dir", folder],
                               stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
        if r.returncode != 0:
            sys.exit(f"cv_prediction.py: the short run failed (exit {r.returncode}): see {folder}/driver.log")
        with open(stamp + ".tmp", "w") as f:
            json.dump(runs.RUN_VERSION, f)
        os.replace(stamp + ".tmp", stamp)
    res = results.read(os.path.join(folder, "results"))
    t = np.asarray(res.coating["time"], float) - float(res.manifest["coating_start"])
    return t, np.asarray(res.coating["cv"], float), res


def renewal_a(res):
    """A = mu_T Var(D - (mu_D/mu_T) T) / mu_D^2 from the tracked particles' passes (dose D: the C_m
    a pass adds; T: from one pass's exit to the next one's exit), over their second half."""
    cm = res.particles_cm
    ids = np.unique(cm["id"])
    gap = float(res.manifest.get("circulation_gap", circulation.DEFAULT_GAP))
    doses, intervals = [], []
    for i in ids:
        sel = cm["id"] == i
        t, c = np.asarray(cm["time"][sel], float), np.asarray(cm["cm"][sel], float)
        half = t >= t[0] + 0.5 * (t[-1] - t[0])
        p = circulation.passes(t[half], c[half], gap)
        for (e0, x0), (e1, x1) in zip(p, p[1:]):
            # the pass's C_m grew from the sample before its first increase to its last sample
            k0, k1 = np.searchsorted(t, e1) - 1, np.searchsorted(t, x1)
            doses.append(float(c[k1] - c[max(k0, 0)]))
            intervals.append(x1 - x0)
    if len(doses) < 20:
        return math.nan, 0
    d, T = np.array(doses), np.array(intervals)
    rate = d.mean() / T.mean()
    return float(T.mean() * np.var(d - rate * T) / d.mean() ** 2), len(d)


def predict(t, cv, until, grid, rng):
    """Fits per window and the joined band on `grid`."""
    fits, samples = [], []
    for w in WINDOWS:
        pick = np.arange(w, until + 1e-9, SPACING)
        y = np.interp(pick, t, cv)
        (a, t0), cov = curve_fit(model, pick, y, p0=(0.5, 0.5), bounds=([1e-6, -w + 1e-3], [100.0, 100.0]))
        fits.append({"window_start_s": w, "A": float(a), "t0_s": float(t0)})
        draws = rng.multivariate_normal([a, t0], cov, size=2000)
        draws = draws[(draws[:, 0] > 0) & (draws[:, 1] > -grid[0])]
        samples.append(np.array([model(grid, *p) for p in draws]))
    central = np.median([model(grid, f["A"], f["t0_s"]) for f in fits], axis=0)
    joined = np.vstack(samples)
    return fits, central, np.percentile(joined, 2.5, axis=0), np.percentile(joined, 97.5, axis=0)


def noise_floor():
    """Cv's run-to-run relative spread (validation/results/work_precision/work_precision.json)."""
    path = os.path.join(ROOT, "validation", "results", "work_precision", "work_precision.json")
    try:
        return float(json.load(open(path))["noise_floor"]["cv"]), os.path.relpath(path, ROOT)
    except (OSError, KeyError, ValueError):
        return 0.0, "none (no work_precision.json)"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--short-run", default=SHORT_RUN)
    p.add_argument("--until", type=float, default=1.5, help="s of coating the prediction may use")
    p.add_argument("--to", type=float, default=5.0, help="s of coating to predict to")
    a = p.parse_args()
    if not (max(WINDOWS) + 4 * SPACING < a.until < a.to):
        sys.exit(f"cv_prediction.py: need {max(WINDOWS) + 4 * SPACING:g} < --until < --to")
    rng = np.random.default_rng(1)
    tl, cvl = long_series()
    if tl[-1] < a.to - 0.01:
        sys.exit(f"cv_prediction.py: the long run ends at {tl[-1]:.3f} s of coating, before --to {a.to} s")
    grid = np.linspace(a.until, a.to, 36)
    floor, floor_source = noise_floor()
    measured = np.interp(grid, tl, cvl)
    cases = {"own first part": (tl[tl <= a.until + 1e-9], cvl[tl <= a.until + 1e-9], None)}
    if not a.quick:
        ts, cvs, res = short_run(a.short_run)
        if ts[-1] < a.until - 0.01:
            sys.exit(f"cv_prediction.py: {a.short_run} holds {ts[-1]:.3f} s of coating, less than --until {a.until}")
        cases["independent run"] = (ts, cvs, res)
    out_rows, report, failures = [], {}, []
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(tl, cvl, color="k", lw=1.2, label="5 s run (Fig. 9, 1.8 u_mf)")
    for (name, (t, cv, res)), colour in zip(cases.items(), ("tab:blue", "tab:orange")):
        fits, central, lo, hi = predict(t, cv, a.until, grid, rng)
        lo, hi = np.minimum(lo, central * (1 - 2 * floor)), np.maximum(hi, central * (1 + 2 * floor))
        err_end = float(central[-1] / measured[-1] - 1)
        inside = float(np.mean((measured >= lo) & (measured <= hi)))
        entry = {"fits": fits, "cv_predicted_end": float(central[-1]), "band_end": [float(lo[-1]), float(hi[-1])],
                 "cv_measured_end": float(measured[-1]), "error_end": err_end, "share_of_times_inside_band": inside,
                 "rms_relative_error": float(np.sqrt(np.mean((central / measured - 1) ** 2)))}
        if res is not None:
            entry["A_renewal_from_passes"], entry["passes"] = renewal_a(res)
            entry["cv_at_until_short_vs_long"] = float(np.interp(a.until, t, cv) / np.interp(a.until, tl, cvl) - 1)
        report[name] = entry
        for g, c, l, h, m in zip(grid, central, lo, hi, measured):
            out_rows.append([name, f"{g:.4g}", f"{c:.6g}", f"{l:.6g}", f"{h:.6g}", f"{m:.6g}"])
        ax.plot(t[t >= 0], cv[t >= 0], color=colour, lw=0.8, alpha=0.7)
        ax.plot(grid, central, color=colour, ls="--", label=f"predicted from {name} (to {a.until:g} s)")
        ax.fill_between(grid, lo, hi, color=colour, alpha=0.2)
        print(f"cv_prediction: {name}: Cv at {a.to:g} s predicted {central[-1]:.4f} [{lo[-1]:.4f}, {hi[-1]:.4f}], "
              f"measured {measured[-1]:.4f} ({100 * err_end:+.1f} %); measured inside the band at {100 * inside:.0f} % of the times"
              + (f"; A fitted {np.median([f['A'] for f in fits]):.3f}, from the passes {entry['A_renewal_from_passes']:.3f}"
                 f" ({entry['passes']} passes)" if res is not None else ""))
    checked = "independent run" if "independent run" in report else "own first part"
    if abs(report[checked]["error_end"]) > TOLERANCE:
        failures.append(f"{checked}: Cv at {a.to:g} s off by {100 * report[checked]['error_end']:+.1f} % (> {100 * TOLERANCE:.0f} %)")
    ax.set_xlabel("coating time (s)")
    ax.set_ylabel("Cv of C_m (eq. 19)")
    ax.set_ylim(0, 1.2)
    ax.axvline(a.until, color="0.6", ls=":", lw=1)
    ax.legend(fontsize=7)
    ax.set_title("Cv beyond the simulated time: Cv^2 = A / (t + t0)", fontsize=9)
    fig.tight_layout()
    out = os.path.join(ROOT, "validation", "run", "cv-prediction-quick") if a.quick else \
        os.path.join(ROOT, "validation", "results", "cv_prediction")
    os.makedirs(out, exist_ok=True)
    results.save_figure(fig, os.path.join(out, "cv_prediction.png"), dpi=110)
    with open(os.path.join(out, "cv_prediction.csv.tmp"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["source", "time", "cv_predicted", "band_low", "band_high", "cv_measured"])
        w.writerows(out_rows)
    os.replace(os.path.join(out, "cv_prediction.csv.tmp"), os.path.join(out, "cv_prediction.csv"))
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    summary = {"command": " ".join(["/usr/bin/python3", os.path.relpath(os.path.abspath(sys.argv[0]), ROOT)] + sys.argv[1:]),
               "commit": commit or "unknown", "date": datetime.date.today().isoformat(), "run_version": runs.RUN_VERSION,
               "until_s": a.until, "to_s": a.to,
               "simulated_time_saved": 1 - (a.until + 0.3) / (a.to + 0.3), "tolerance": TOLERANCE,
               "band_noise_floor": {"cv": floor, "source": floor_source}, "predictions": report,
               "passed": not failures}
    with open(os.path.join(out, "cv_prediction.json.tmp"), "w") as f:
        json.dump(summary, f, indent=1)
    os.replace(os.path.join(out, "cv_prediction.json.tmp"), os.path.join(out, "cv_prediction.json"))
    for f in failures:
        print("cv_prediction: FAIL " + f)
    print(f"cv_prediction: wrote {out}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
