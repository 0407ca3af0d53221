#!/usr/bin/python3
"""Cv beyond the simulated time: predict Cv(t) of a long coating run from the stationary part of a
short one, with an uncertainty band, and check the prediction against long runs.

Model (renewal theory). Once the bed is stationary, each particle's coating mass is a renewal-
reward process: passes through the spray zone at circulation intervals T, a dose D per pass. For
such a process the mean grows as t mu_D / mu_T and the variance as t Var(D - (mu_D/mu_T) T) / mu_T,
so Cv(t)^2 = A / t at long times, A = mu_T Var(D - (mu_D/mu_T) T) / mu_D^2, the correlation of D
and T included. The start (every C_m zero, the first entry delayed) shifts the time:
    Cv(t)^2 = A / (t + t0).
A and t0 are fitted on a run's Cv(t) over coating times [w, --until] for several window starts w
(samples every 0.05 s, about half a circulation time, so that they are not one correlated sample);
the prediction is the median over the windows.

The band is measured, not assumed. A single run of a chaotic bed is one draw, and the fits'
covariance knows nothing of that: two beds of the same case differ at 1.5 s by several noise
floors. So every bed of the committed 5 s runs of Fig. 9 at 1.8 u_mf (validation/results/paper/
fig09.csv, seeds 1..N, N >= 2; three today) is predicted from its own first --until s. The sample
standard deviation of those N predictions, relative to their mean, is how far one short run's
prediction of the case's Cv (the beds' mean) spreads: a single run's band is the fits' 2.5-97.5 %
range over their covariances, joined over the windows, widened to +-2 such spreads, and is reported
against the beds' mean measured Cv (not asserted: a band made from the beds' own spread cannot
fail for them). A of the fit is compared with A from the tracked particles' passes
(rfbcoating.circulation), the renewal theory's own value.

Asserted, on the committed runs (the quick mode too): the beds' mean prediction of Cv at --to
against their mean measured Cv there, within the 95 % bound of the paired difference, t(0.975,
N - 1) s_d / sqrt(N), s_d the sample standard deviation over the beds of (prediction - its own
long run). With three beds the bound is wide (t = 4.30): it tells a law that is wrong by some
20 % at 5 s, not one wrong by 10 %.
Full mode, besides: a short run made here (cases/rfb-reduced, 1.8 s, made when missing) from the
seed-2 bed with the figures' spray cone (validation/paper/paper_runs.seed_bed), the way a user
would predict, reported against the beds' mean like theirs. Its first
1.8 s repeat Fig. 9's seed-2 run to the bit when the solver is the same, so it also shows whether
the committed runs are reproduced here (its Cv against seed 2's at the samples both hold is
reported, not asserted: fig09.csv keeps 6 digits).
Results: validation/results/cv_prediction/ (CSV, JSON with the command, commit and date, PNG).

  validation/cv_prediction.py [--quick] [--short-run DIR] [--until 1.5] [--to 5]

--quick (ctest, label validation): the committed runs only, no run."""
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
from scipy.stats import t as t_dist  # noqa: E402

from rfbcoating import circulation, results, runs  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, ".."))
LONG = os.path.join(ROOT, "validation", "results", "paper", "fig09.csv")
SHORT_RUN = os.path.join(ROOT, "validation", "run", "cv-prediction", "rfb-G10-1.8umf-1.8s-seed2")
WINDOWS = (0.3, 0.5, 0.75)  # s of coating: where the fits start
SPACING = 0.05  # s between the fitted samples


def model(t, a, t0):
    return np.sqrt(a / (t + t0))


def long_runs():
    """{seed: (coating time, Cv)} of the committed 5 s runs at 1.8 u_mf, every seed of the file."""
    try:
        with open(LONG, newline="") as f:
            rows = [r for r in csv.DictReader(f) if r.get("u0_over_umf") == "1.8"]
    except OSError as e:
        sys.exit(f"cv_prediction.py: cannot read the committed 5 s runs {LONG}: {e.strerror} "
                 "(validation/paper/fig09_cv_gas_velocity.py makes them)")
    beds = {}
    try:
        for r in rows:
            beds.setdefault(int(float(r.get("seed") or 1)), []).append((float(r["time"]), float(r["cv"])))
    except (KeyError, TypeError, ValueError) as e:
        sys.exit(f"cv_prediction.py: {LONG}: a row without a number in its seed, time or cv column ({e})")
    if len(beds) < 2:
        sys.exit(f"cv_prediction.py: {LONG}: {len(beds)} bed(s) at u0_over_umf 1.8; the band needs the spread of at least 2")
    # in time order (np.interp and the first part's slice need it)
    return {k: (np.array([t for t, _ in sorted(v)]), np.array([c for _, c in sorted(v)])) for k, v in sorted(beds.items())}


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
    beds = long_runs()
    for k, (tl, _) in beds.items():
        if tl[-1] < a.to - 0.01:
            sys.exit(f"cv_prediction.py: {LONG}: seed {k} ends at {tl[-1]:.3f} s of coating, before --to {a.to} s")
    grid = np.linspace(a.until, a.to, 36)
    n = len(beds)

    # every bed predicted from its own first part: the spread of a single-run prediction
    own = {}
    for k, (tl, cvl) in beds.items():
        pick = tl <= a.until + 1e-9
        own[k] = predict(tl[pick], cvl[pick], a.until, grid, rng)  # fits, central, low, high
    centrals = np.array([own[k][1] for k in beds])
    measured = np.array([np.interp(grid, *beds[k]) for k in beds])
    mean_pred, mean_meas = centrals.mean(axis=0), measured.mean(axis=0)
    # what one short run's prediction of the case's Cv is off by: the beds' spread of predictions
    spread = centrals.std(axis=0, ddof=1) / mean_pred  # relative, per time
    # the mean against the mean: each bed's prediction is paired with its own long run, so the
    # standard error is that of the beds' differences, and N - 1 degrees of freedom set the bound
    diff = centrals - measured
    bound = t_dist.ppf(0.975, n - 1) * diff.std(axis=0, ddof=1) / math.sqrt(n)

    def band(central, lo, hi):
        return np.minimum(lo, central * (1 - 2 * spread)), np.maximum(hi, central * (1 + 2 * spread))

    out_rows, report, failures = [], {"beds": {}}, []
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    greys = ("0.15", "0.4", "0.6", "0.75")
    for (k, (tl, cvl)), grey in zip(beds.items(), greys * n):
        ax.plot(tl, cvl, color=grey, lw=0.9, label=f"5 s run, seed {k} (Fig. 9, 1.8 u_mf)")

    def record(name, central, lo, hi, meas, fits, colour, single=True, fill=True):
        """The entry of one prediction against `meas` (the beds' mean measured Cv): reported; the
        test is the mean's, below (a band made from the beds' own spread cannot fail for them)."""
        entry = {"fits": fits, "cv_predicted_end": float(central[-1]), "band_end": [float(lo[-1]), float(hi[-1])],
                 "cv_measured_end": float(meas[-1]), "error_end": float(central[-1] / meas[-1] - 1),
                 "share_of_times_inside_band": float(np.mean((meas >= lo) & (meas <= hi))),
                 "rms_relative_error": float(np.sqrt(np.mean((central / meas - 1) ** 2)))}
        for g, c, l, h, m in zip(grid, central, lo, hi, meas):
            out_rows.append([name, f"{g:.4g}", f"{c:.6g}", f"{l:.6g}", f"{h:.6g}", f"{m:.6g}"])
        ax.plot(grid, central, color=colour, ls="--" if single else "-", lw=0.9 if single else 1.6,
                label=f"predicted from {name} (to {a.until:g} s)")
        if fill:  # one single-run band shown, and the mean's: the rest overlap it
            ax.fill_between(grid, lo, hi, color=colour, alpha=0.12 if single else 0.3,
                            label=f"band of {name}")
        print(f"cv_prediction: {name}: Cv at {a.to:g} s predicted {central[-1]:.4f} [{lo[-1]:.4f}, {hi[-1]:.4f}], "
              f"the beds' mean measured {meas[-1]:.4f} ({100 * entry['error_end']:+.1f} %); inside the band at "
              f"{100 * entry['share_of_times_inside_band']:.0f} % of the times")
        return entry

    colours = ("tab:blue", "tab:green", "tab:purple", "tab:brown")
    for (k, (fits, central, lo, hi)), m, colour in zip(own.items(), measured, colours * n):
        entry = record(f"seed {k}'s first part", central, *band(central, lo, hi), mean_meas, fits, colour,
                       fill=k == min(beds))
        entry["error_end_against_its_own_run"] = float(central[-1] / m[-1] - 1)
        report["beds"][str(k)] = entry

    # the beds' mean prediction against their mean measured Cv, within the 95 % bound of the
    # paired difference
    report["mean of the beds"] = record(f"the {n} beds' mean", mean_pred, mean_pred - bound, mean_pred + bound,
                                        mean_meas, None, "tab:red", single=False)
    report["mean of the beds"].update({"difference_end": float(diff[:, -1].mean()), "bound_end": float(bound[-1])})
    if abs(diff[:, -1].mean()) > bound[-1]:
        failures.append(f"the {n} beds' mean prediction of Cv at {a.to:g} s, {mean_pred[-1]:.4f}, is "
                        f"{diff[:, -1].mean():+.4f} from their mean measured {mean_meas[-1]:.4f}: beyond the 95 % bound "
                        f"of the paired difference ({bound[-1]:.4f}, t with {n - 1} degrees of freedom)")
    print(f"cv_prediction: a single run's prediction of the case's Cv at {a.to:g} s spreads by {100 * spread[-1]:.1f} % "
          f"({n} beds; against its own run: {', '.join(f'{100 * (c / m - 1):+.1f}' for c, m in zip(centrals[:, -1], measured[:, -1]))} %); "
          f"the mean's difference {diff[:, -1].mean():+.4f}, bound {bound[-1]:.4f}")

    if not a.quick:
        ts, cvs, res = short_run(a.short_run)
        if ts[-1] < a.until - 0.01:
            sys.exit(f"cv_prediction.py: {a.short_run} holds {ts[-1]:.3f} s of coating, less than --until {a.until}")
        fits, central, lo, hi = predict(ts, cvs, a.until, grid, rng)
        entry = record("a run made here (seed-2 bed, 1.8 s)", central, *band(central, lo, hi), mean_meas, fits, "tab:orange")
        entry["A_renewal_from_passes"], entry["passes"] = renewal_a(res)
        if 2 in beds:
            # at the samples both series hold (fig09.csv keeps fewer), up to --until: 0 to its 6 digits
            # when the run here repeats the committed one
            tb, cb = beds[2]
            both, ib, ih = np.intersect1d(np.round(tb, 6), np.round(ts, 6), return_indices=True)
            keep = both <= a.until + 1e-9
            entry["cv_vs_seed2_max_relative"] = float(np.max(np.abs(cvs[ih][keep] / cb[ib][keep] - 1))) if keep.any() else math.nan
            entry["cv_vs_seed2_samples"] = int(keep.sum())
        report["run made here"] = entry
        ax.plot(ts[ts >= 0], cvs[ts >= 0], color="tab:orange", lw=0.8, alpha=0.7)
        print(f"cv_prediction: the run made here: A fitted {np.median([f['A'] for f in fits]):.3f} s, from the "
              f"passes {entry['A_renewal_from_passes']:.3f} s ({entry['passes']} passes)"
              + (f"; its Cv against seed 2's committed one: at most {entry['cv_vs_seed2_max_relative']:.1e} relative "
                 f"at the {entry['cv_vs_seed2_samples']} samples both hold" if 2 in beds else ""))

    ax.set_xlabel("coating time (s)")
    ax.set_ylabel("Cv of C_m (eq. 19)")
    ax.set_ylim(0, 1.2)
    ax.axvline(a.until, color="0.6", ls=":", lw=1)
    ax.legend(fontsize=6)
    ax.set_title("Cv beyond the simulated time: Cv^2 = A / (t + t0)", fontsize=9)
    fig.tight_layout()
    out = os.path.join(ROOT, "validation", "run", "cv-prediction-quick") if a.quick else \
        os.path.join(ROOT, "validation", "results", "cv_prediction")
    os.makedirs(out, exist_ok=True)
    results.save_figure(fig, os.path.join(out, "cv_prediction.png"), dpi=110)
    # temporaries of this process's own name: the quick mode runs in two ctests, maybe at once
    tmp = f".{os.getpid()}.tmp"
    with open(os.path.join(out, "cv_prediction.csv" + tmp), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["source", "time", "cv_predicted", "band_low", "band_high", "cv_measured"])
        w.writerows(out_rows)
    os.replace(os.path.join(out, "cv_prediction.csv" + tmp), os.path.join(out, "cv_prediction.csv"))
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    summary = {"command": " ".join(["/usr/bin/python3", os.path.relpath(os.path.abspath(sys.argv[0]), ROOT)] + sys.argv[1:]),
               "commit": commit or "unknown", "date": datetime.date.today().isoformat(), "run_version": runs.RUN_VERSION,
               "until_s": a.until, "to_s": a.to, "beds": n,
               "simulated_time_saved": 1 - (a.until + 0.3) / (a.to + 0.3),
               "prediction_spread_end": float(spread[-1]),
               "predictions": report, "failures": failures, "passed": not failures}
    with open(os.path.join(out, "cv_prediction.json" + tmp), "w") as f:
        json.dump(summary, f, indent=1)
    os.replace(os.path.join(out, "cv_prediction.json" + tmp), os.path.join(out, "cv_prediction.json"))
    for f in failures:
        print("cv_prediction: FAIL " + f)
    print(f"cv_prediction: wrote {out}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
