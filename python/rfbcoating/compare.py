"""rfb-compare A B [--tolerances FILE] [--out DIR]: two rfb-results/1 folders side by side
(docs/results-format.md#rfb-compare).

Both runs are put on the coating time t - coating_start (each manifest's spray start). Metrics:
Cv(t) on the common range (max and RMS relative difference), the C_m distributions at the last
matched sampling time (Kolmogorov-Smirnov distance of C_m / mean, mean and std ratios), the
circulation time (mean and median with bootstrap 95 % intervals, their ratios), the pressure drop
(mean, std, dominant frequency), the radial solid-fraction profile (relative L1 difference) and
the bed height (mean). Writes DIR/report.md, DIR/metrics.json and PNG plots; prints one verdict
line per metric. Exit 0 when every metric holds its tolerance, 1 when one fails, 2 on bad input.
"""
import argparse
import json
import math
import os
import sys

import numpy as np

from . import results
from .results import ResultsError

KS_C95 = 1.358  # two-sample Kolmogorov-Smirnov: D > c sqrt((n + m) / (n m)) rejects at 5 %
BOOTSTRAP = 1000  # resamples
BATCHES = 10  # batch means of a time series, for its standard errors

# Every tolerance: "auto" (from the statistics' own sampling error, docs/results-format.md) or a
# number. The numbers mean: *_rel a relative difference, *_ratio |B/A - 1|, *_hz a difference in Hz.
DEFAULT_TOLERANCES = {
    "cv_max_rel": "auto", "cv_rms_rel": "auto",
    "cm_ks": "auto", "cm_mean_ratio": "auto", "cm_std_ratio": "auto",
    "circulation_mean_ratio": "auto", "circulation_median_ratio": "auto",
    "dp_mean_rel": "auto", "dp_std_ratio": "auto", "dp_frequency_hz": "auto",
    "radial_l1": "auto", "bed_height_mean_rel": "auto",
}


class Metric:
    """One line of the verdict: the values of A and B, their difference, the tolerance it is held
    to and how that tolerance was set; passed None = not compared."""

    def __init__(self, name, a, b, difference, tolerance, passed, how, note=""):
        self.name, self.a, self.b, self.difference = name, a, b, difference
        self.tolerance, self.passed, self.how, self.note = tolerance, passed, how, note

    def verdict(self):
        return "n/a" if self.passed is None else ("PASS" if self.passed else "FAIL")

    def line(self):
        if self.passed is None:
            return "%-26s n/a   %s" % (self.name, self.note)
        return "%-26s %s  A %s  B %s  difference %s  tolerance %s (%s)%s" % (
            self.name, self.verdict(), fmt(self.a), fmt(self.b), fmt(self.difference), fmt(self.tolerance),
            self.how, ("  " + self.note) if self.note else "")

    def as_dict(self):
        return {k: getattr(self, k) for k in ("name", "a", "b", "difference", "tolerance", "how", "note")} | {
            "verdict": self.verdict()}


def fmt(x):
    if x is None:
        return "-"
    if isinstance(x, (list, tuple)):
        return "[" + ", ".join(fmt(v) for v in x) + "]"
    return "%.4g" % x


def not_compared(name, note):
    return Metric(name, None, None, None, None, None, "", note)


# ------------------------------------------------------------------------------------ tolerances

def read_tolerances(path):
    tol = dict(DEFAULT_TOLERANCES)
    if path is None:
        return tol
    try:
        with open(path) as f:
            given = json.load(f)
    except OSError as e:
        raise ResultsError("%s: cannot read the tolerances file: %s" % (path, e.strerror)) from None
    except ValueError as e:
        raise ResultsError("%s: not JSON: %s" % (path, e)) from None
    if not isinstance(given, dict):
        raise ResultsError("%s: expected a JSON object {\"key\": number or \"auto\"}" % path)
    for key, value in given.items():
        if key not in tol:
            raise ResultsError("%s: unknown key '%s' (valid: %s)" % (path, key, ", ".join(sorted(tol))))
        ok = value == "auto" or (isinstance(value, (int, float)) and not isinstance(value, bool)
                                 and math.isfinite(value) and value >= 0)
        if not ok:
            raise ResultsError("%s: key '%s': expected a number >= 0 or \"auto\", got %r" % (path, key, value))
        tol[key] = value
    return tol


def held(tolerances, key, auto_value, difference):
    """(tolerance, passed, how) of a difference against tolerances[key], "auto" -> auto_value. A
    difference equal to the tolerance up to round-off holds: a median of time samples moves in
    whole sampling steps, and a tolerance of one step, made from other sums of the same steps,
    differs from a one-step difference in the last digits (relative slack 1e-9)."""
    value = tolerances[key]
    tolerance, how = (auto_value, "auto") if value == "auto" else (float(value), "given")
    return tolerance, bool(difference <= tolerance * (1.0 + 1e-9) + 1e-15), how


# ---------------------------------------------------------------------------------- statistics

def bootstrap(values, statistic, rng, resamples=BOOTSTRAP):
    """Statistic of `resamples` resamples with replacement of values."""
    values = np.asarray(values, dtype=float)
    out = np.empty(resamples)
    for k in range(resamples):
        out[k] = statistic(values[rng.integers(0, len(values), len(values))])
    return out


def interval95(samples):
    return [float(np.percentile(samples, 2.5)), float(np.percentile(samples, 97.5))]


def ratio_metric(name, a, b, statistic, tolerances, key, rng):
    """B/A of a statistic of two samples; auto: holds when 1 lies in the bootstrap 95 % interval of
    the ratio (independent resamples of A and B)."""
    sa, sb = statistic(a), statistic(b)
    if sa == 0:
        return not_compared(name, "A's value is 0, no ratio")
    ratio = sb / sa
    boot_a, boot_b = bootstrap(a, statistic, rng), bootstrap(b, statistic, rng)
    with np.errstate(divide="ignore", invalid="ignore"):
        ci = interval95(boot_b / boot_a)
    auto = max(ci[1] - 1.0, 1.0 - ci[0], 0.0)  # |ratio - 1| this far is inside the interval
    tolerance, passed, how = held(tolerances, key, auto, abs(ratio - 1.0))
    m = Metric(name, sa, sb, ratio - 1.0, tolerance, passed, how,
               "ratio B/A %.4g, bootstrap 95 %% interval [%.4g, %.4g]" % (ratio, ci[0], ci[1]))
    m.ratio, m.ci, m.ci_a, m.ci_b = ratio, ci, interval95(boot_a), interval95(boot_b)
    return m


def batch_errors(values):
    """Standard errors of the mean and of the std of a correlated series by batch means."""
    batches = np.array_split(np.asarray(values, dtype=float), BATCHES)
    if min(len(b) for b in batches) < 2:
        return math.inf, math.inf
    means = [b.mean() for b in batches]
    stds = [b.std() for b in batches]
    return float(np.std(means, ddof=1) / math.sqrt(BATCHES)), float(np.std(stds, ddof=1) / math.sqrt(BATCHES))


def dominant_frequency(t, y):
    """Frequency (Hz) of the largest peak of the spectrum of y (mean removed, resampled on a
    uniform grid at the median step), f = 0 excluded; and the resolution 1 / duration."""
    dt = float(np.median(np.diff(t)))
    grid = np.arange(t[0], t[-1] + 0.5 * dt, dt)
    u = np.interp(grid, t, y)
    u = u - u.mean()
    power = np.abs(np.fft.rfft(u)) ** 2
    f = np.fft.rfftfreq(len(u), dt)
    if len(f) < 2:
        return math.nan, math.inf, f, power
    k = 1 + int(np.argmax(power[1:]))
    return float(f[k]), 1.0 / (grid[-1] - grid[0] + dt), f, power


# --------------------------------------------------------------------------------- the metrics

def coating_time(res, table):
    return res.__dict__[table]["time"] - float(res.manifest["coating_start"])


def common_range(a, b, file, column="time", after_spray=False):
    """Common range of two time arrays (coating time); ResultsError naming both files when empty."""
    lo, hi = max(a.min(initial=math.inf), b.min(initial=math.inf)), min(a.max(initial=-math.inf), b.max(initial=-math.inf))
    if after_spray:
        lo = max(lo, 0.0)
    if not len(a) or not len(b) or hi <= lo:
        raise ResultsError("%s and %s: no overlap in column '%s' (coating time t - coating_start: A %s, B %s%s)" % (
            file[0], file[1], column, span(a), span(b), ", from the spray start on" if after_spray else ""))
    return lo, hi


def span(t):
    return "[%.4g, %.4g] s" % (t.min(), t.max()) if len(t) else "no rows"


def cv_metrics(A, B, tol, particles):
    files = (A.path("coating"), B.path("coating"))
    ta, tb = coating_time(A, "coating"), coating_time(B, "coating")
    lo, hi = common_range(ta, tb, files)
    cva, cvb = A.coating["cv"], B.coating["cv"]
    keep = (ta >= lo) & (ta <= hi) & (A.coating["mean_cm"] > 0) & (cva > 0)
    if not keep.any():
        return [not_compared("cv_max_rel", "A has no coated sample in the common range"),
                not_compared("cv_rms_rel", "A has no coated sample in the common range")], None
    t, ref = ta[keep], cva[keep]
    other = np.interp(t, tb, cvb)
    rel = (other - ref) / ref
    # normal-theory standard error of a coefficient of variation of N values: Cv sqrt((1 + 2 Cv^2) / 2N)
    se = np.sqrt((1 + 2 * ref ** 2) / (2 * particles))
    max_rel, rms_rel = float(np.max(np.abs(rel))), float(np.sqrt(np.mean(rel ** 2)))
    out = []
    for key, value, auto, what in (("cv_max_rel", max_rel, 3 * math.sqrt(2) * float(se.max()), "max"),
                                   ("cv_rms_rel", rms_rel, 1.96 * math.sqrt(2) * float(np.sqrt(np.mean(se ** 2))), "RMS")):
        tolerance, passed, how = held(tol, key, auto, value)
        out.append(Metric(key, None, None, value, tolerance, passed, how,
                          "%s |Cv_B / Cv_A - 1| over coating time [%.4g, %.4g] s, %d samples" % (what, t[0], t[-1], len(t))))
    return out, (t, ref, other)


def matched_times(ta, tb):
    """Pairs (time of A, time of B) of sampled times within half the finer sampling interval."""
    ua, ub = np.unique(ta), np.unique(tb)
    step = min([float(np.median(np.diff(u))) for u in (ua, ub) if len(u) > 1] or [math.inf])
    pairs = []
    for t in ua:
        k = int(np.argmin(np.abs(ub - t)))
        if abs(ub[k] - t) <= 0.5 * step + 1e-12 or (step == math.inf and abs(ub[k] - t) <= 1e-9):
            pairs.append((t, ub[k]))
    return pairs


def cm_metrics(A, B, tol, rng):
    names = ("cm_ks", "cm_mean_ratio", "cm_std_ratio")
    ta, tb = coating_time(A, "particles_cm"), coating_time(B, "particles_cm")
    cma, cmb = A.particles_cm["cm"], B.particles_cm["cm"]
    pairs = [(s, u) for s, u in matched_times(ta, tb)
             if s > 0 and cma[ta == s].mean() > 0 and cmb[tb == u].mean() > 0]
    if not pairs:
        return [not_compared(n, "no matched sampling time after the spray start with C_m > 0 in both") for n in names], None
    from scipy.stats import ks_2samp
    ks = [ks_2samp(cma[ta == s] / cma[ta == s].mean(), cmb[tb == u] / cmb[tb == u].mean()).statistic for s, u in pairs]
    s, u = pairs[-1]
    a, b = cma[ta == s], cmb[tb == u]
    n, m = len(a), len(b)
    tolerance, passed, how = held(tol, "cm_ks", KS_C95 * math.sqrt((n + m) / (n * m)), ks[-1])
    out = [Metric("cm_ks", None, None, float(ks[-1]), tolerance, passed, how,
                  "KS distance of C_m / mean at coating time %.4g s (%d and %d particles); max over %d matched times %.4g"
                  % (s, n, m, len(pairs), max(ks)))]
    units = (A.manifest.get("cm_unit"), B.manifest.get("cm_unit"))
    if None not in units and units[0] != units[1]:
        out += [not_compared(k, "C_m units differ (%s, %s)" % units) for k in names[1:]]
    else:
        out.append(ratio_metric("cm_mean_ratio", a, b, np.mean, tol, "cm_mean_ratio", rng))
        out.append(ratio_metric("cm_std_ratio", a, b, np.std, tol, "cm_std_ratio", rng))
    return out, (s, a, b, pairs, ks)


def circulation_metrics(A, B, tol, rng):
    a, b = A.circulation["interval"], B.circulation["interval"]
    if len(a) < 2 or len(b) < 2:
        note = "fewer than 2 completed circulations (A %d, B %d)" % (len(a), len(b))
        return [not_compared("circulation_mean_ratio", note), not_compared("circulation_median_ratio", note)], None
    return [ratio_metric("circulation_mean_ratio", a, b, np.mean, tol, "circulation_mean_ratio", rng),
            ratio_metric("circulation_median_ratio", a, b, np.median, tol, "circulation_median_ratio", rng)], (a, b)


def series_window(A, B, table, column):
    files = (A.path(table), B.path(table))
    ta, tb = coating_time(A, table), coating_time(B, table)
    lo, hi = common_range(ta, tb, files, after_spray=True)
    ka, kb = (ta >= lo) & (ta <= hi), (tb >= lo) & (tb <= hi)
    return (ta[ka], getattr(A, table)[column][ka]), (tb[kb], getattr(B, table)[column][kb])


def mean_metric(name, ya, yb, tol):
    ea, eb = batch_errors(ya)[0], batch_errors(yb)[0]
    ma, mb = float(np.mean(ya)), float(np.mean(yb))
    if ma == 0:
        return not_compared(name, "A's mean is 0")
    rel = abs(mb - ma) / abs(ma)
    tolerance, passed, how = held(tol, name, 1.96 * math.hypot(ea, eb) / abs(ma), rel)
    return Metric(name, ma, mb, rel, tolerance, passed, how, "|mean_B / mean_A - 1|; batch-means standard errors %.3g, %.3g" % (ea, eb))


def pressure_metrics(A, B, tol):
    names = ("dp_mean_rel", "dp_std_ratio", "dp_frequency_hz")
    if A.pressure_drop is None or B.pressure_drop is None:
        return [not_compared(n, "no pressure_drop.csv in %s" % ("A" if A.pressure_drop is None else "B")) for n in names], None
    (ta, ya), (tb, yb) = series_window(A, B, "pressure_drop", "dp")
    if len(ya) < 4 or len(yb) < 4:
        return [not_compared(n, "fewer than 4 samples from the spray start on") for n in names], None
    out = [mean_metric("dp_mean_rel", ya, yb, tol)]
    sa, sb = float(np.std(ya)), float(np.std(yb))
    ea, eb = batch_errors(ya)[1], batch_errors(yb)[1]
    if sa == 0:
        out.append(not_compared("dp_std_ratio", "A's drop is constant"))
    else:
        auto = 1.96 * math.hypot(ea / sa, eb / sb) if sb > 0 else math.inf
        tolerance, passed, how = held(tol, "dp_std_ratio", auto, abs(sb / sa - 1))
        out.append(Metric("dp_std_ratio", sa, sb, sb / sa - 1, tolerance, passed, how, "std B/A - 1 (bubbling amplitude)"))
    fa, resa, _, _ = dominant_frequency(ta, ya)
    fb, resb, _, _ = dominant_frequency(tb, yb)
    tolerance, passed, how = held(tol, "dp_frequency_hz", 2 * max(resa, resb), abs(fb - fa))
    out.append(Metric("dp_frequency_hz", fa, fb, abs(fb - fa), tolerance, passed, how,
                      "dominant frequency of the drop (bubbling); resolution %.3g Hz" % max(resa, resb)))
    return out, ((ta, ya), (tb, yb))


def radial_metrics(A, B, tol):
    if A.radial_profile is None or B.radial_profile is None:
        return [not_compared("radial_l1", "no radial_profile.csv in %s" % ("A" if A.radial_profile is None else "B"))], None
    ra, pa = A.radial_profile["r"], A.radial_profile["solid_fraction"]
    rb, pb = B.radial_profile["r"], B.radial_profile["solid_fraction"]
    lo, hi = common_range(ra, rb, (A.path("radial_profile"), B.path("radial_profile")), column="r")
    keep = (ra >= lo) & (ra <= hi)
    r, ref, other = ra[keep], pa[keep], np.interp(ra[keep], rb, pb)
    width = np.gradient(r) if len(r) > 1 else np.ones(1)
    total = float(np.sum(ref * width))
    if total <= 0:
        return [not_compared("radial_l1", "A's profile holds no solid in the common range")], None
    l1 = float(np.sum(np.abs(other - ref) * width)) / total
    # the profile's own resolution: A against itself shifted by one bin width
    shifted = np.interp(r + float(np.median(width)), ra, pa)
    resolution = float(np.sum(np.abs(shifted - ref) * width)) / total
    tolerance, passed, how = held(tol, "radial_l1", resolution, l1)
    return [Metric("radial_l1", None, None, l1, tolerance, passed, how,
                   "integral |phi_B - phi_A| dr / integral phi_A dr over r in [%.4g, %.4g] m" % (lo, hi))], (r, ref, other)


def bed_height_metrics(A, B, tol):
    if A.bed_height is None or B.bed_height is None:
        return [not_compared("bed_height_mean_rel", "no bed_height.csv in %s" % ("A" if A.bed_height is None else "B"))], None
    (ta, ya), (tb, yb) = series_window(A, B, "bed_height", "value")
    return [mean_metric("bed_height_mean_rel", ya, yb, tol)], ((ta, ya), (tb, yb))


# -------------------------------------------------------------------------------------- report

def plots(out, data, labels):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    made = []

    def save(fig, name, caption):
        fig.tight_layout()
        results.save_figure(fig, os.path.join(out, name), dpi=110)
        plt.close(fig)
        made.append((name, caption))

    if data.get("cv"):
        t, a, b = data["cv"]
        fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
        ax[0].plot(t, a, label=labels[0]); ax[0].plot(t, b, "--", label=labels[1])
        ax[0].set_xlabel("coating time (s)"); ax[0].set_ylabel("Cv (eq. 19)"); ax[0].legend(fontsize=8)
        ax[1].plot(t, 100 * (b / a - 1)); ax[1].set_xlabel("coating time (s)"); ax[1].set_ylabel("Cv B / A - 1 (%)")
        save(fig, "cv.png", "Cv(t) on the common coating time, and B's relative difference")
    if data.get("cm"):
        s, a, b, pairs, ks = data["cm"]
        fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
        for x, lab, ls in ((a, labels[0], "-"), (b, labels[1], "--")):
            x = np.sort(x / x.mean())
            ax[0].plot(x, np.arange(1, len(x) + 1) / len(x), ls, label=lab)
        ax[0].set_xlabel("C_m / mean at coating time %.3g s" % s); ax[0].set_ylabel("cumulative fraction"); ax[0].legend(fontsize=8)
        ax[1].plot([p[0] for p in pairs], ks, "o-", ms=3); ax[1].set_xlabel("coating time (s)"); ax[1].set_ylabel("KS distance")
        save(fig, "cm_distribution.png", "C_m / mean distributions at the last matched time; KS distance at every matched time")
    if data.get("circulation"):
        a, b = data["circulation"]
        fig, ax = plt.subplots(figsize=(6, 3.8))
        bins = np.histogram_bin_edges(np.concatenate([a, b]), bins=30)
        ax.hist(a, bins, alpha=0.5, density=True, label=labels[0]); ax.hist(b, bins, alpha=0.5, density=True, label=labels[1])
        ax.set_xlabel("circulation interval (s)"); ax.set_ylabel("density"); ax.legend(fontsize=8)
        save(fig, "circulation.png", "circulation intervals")
    if data.get("dp"):
        (ta, ya), (tb, yb) = data["dp"]
        fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
        ax[0].plot(ta, ya, lw=0.8, label=labels[0]); ax[0].plot(tb, yb, lw=0.8, label=labels[1])
        ax[0].set_xlabel("coating time (s)"); ax[0].set_ylabel("pressure drop (Pa)"); ax[0].legend(fontsize=8)
        for t, y, lab in ((ta, ya, labels[0]), (tb, yb, labels[1])):
            _, _, f, p = dominant_frequency(t, y)
            ax[1].semilogy(f[1:], p[1:] + 1e-300, lw=0.8, label=lab)
        ax[1].set_xlabel("frequency (Hz)"); ax[1].set_ylabel("power"); ax[1].legend(fontsize=8)
        save(fig, "pressure_drop.png", "pressure drop from the spray start on, and its spectrum")
    if data.get("radial"):
        r, a, b = data["radial"]
        fig, ax = plt.subplots(figsize=(6, 3.8))
        ax.plot(1e3 * r, a, label=labels[0]); ax.plot(1e3 * r, b, "--", label=labels[1])
        ax.set_xlabel("r (mm)"); ax.set_ylabel("solid fraction"); ax.legend(fontsize=8)
        save(fig, "radial_profile.png", "radial solid-fraction profile")
    if data.get("bed_height"):
        (ta, ya), (tb, yb) = data["bed_height"]
        fig, ax = plt.subplots(figsize=(6, 3.8))
        ax.plot(ta, ya, label=labels[0]); ax.plot(tb, yb, label=labels[1])
        ax.set_xlabel("coating time (s)"); ax.set_ylabel("bed height (m)"); ax.legend(fontsize=8)
        save(fig, "bed_height.png", "bed height")
    return made


def write_report(out, A, B, metrics, figures, tolerances_file):
    lines = ["# rfb-compare", "", "| | A | B |", "|---|---|---|",
             "| folder | `%s` | `%s` |" % (A.folder, B.folder)]
    for k in ("solver", "case", "G", "u0", "u0_over_umf", "particles", "coating_start"):
        lines.append("| %s | %s | %s |" % (k, A.manifest.get(k), B.manifest.get(k)))
    lines += ["", "Tolerances: %s (`auto`: from the statistics' own sampling error, docs/results-format.md)." % (
        "`%s` over the defaults" % tolerances_file if tolerances_file else "the defaults"), "",
        "| metric | verdict | A | B | difference | tolerance | | note |", "|---|---|---|---|---|---|---|---|"]
    for m in metrics:
        lines.append("| %s | **%s** | %s | %s | %s | %s | %s | %s |" % (
            m.name, m.verdict(), fmt(m.a), fmt(m.b), fmt(m.difference), fmt(m.tolerance), m.how, m.note))
    failed = [m.name for m in metrics if m.passed is False]
    lines += ["", "Verdict: " + ("all compared metrics hold" if not failed else "fails " + ", ".join(failed)), ""]
    for name, caption in figures:
        lines += ["![%s](%s)" % (caption, name), "", caption, ""]
    text = "\n".join(lines)
    tmp = os.path.join(out, "report.md.tmp")
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, os.path.join(out, "report.md"))


def compare(folder_a, folder_b, tolerances_file=None, out=None, plot=True):
    """(metrics, report folder); ResultsError on bad input."""
    tol = read_tolerances(tolerances_file)
    A, B = results.read(folder_a), results.read(folder_b)
    rng = np.random.default_rng(0)  # the bootstrap intervals are reproducible
    particles = max(1, min(int(A.manifest["particles"]), int(B.manifest["particles"])))
    metrics, data = [], {}
    for key, (ms, d) in (("cv", cv_metrics(A, B, tol, particles)), ("cm", cm_metrics(A, B, tol, rng)),
                         ("circulation", circulation_metrics(A, B, tol, rng)), ("dp", pressure_metrics(A, B, tol)),
                         ("radial", radial_metrics(A, B, tol)), ("bed_height", bed_height_metrics(A, B, tol))):
        metrics += ms
        data[key] = d
    if out:
        os.makedirs(out, exist_ok=True)
        figures = plots(out, data, ("A", "B")) if plot else []
        write_report(out, A, B, metrics, figures, tolerances_file)
        with open(os.path.join(out, "metrics.json"), "w") as f:
            json.dump({"a": folder_a, "b": folder_b, "metrics": [m.as_dict() for m in metrics]}, f, indent=1)
    return metrics


def main(argv=None):
    p = argparse.ArgumentParser(prog="rfb-compare", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("a", metavar="A", help="results folder (rfb-results/1), the reference")
    p.add_argument("b", metavar="B", help="results folder compared with A")
    p.add_argument("--tolerances", metavar="FILE", help="JSON object overriding default tolerances: {\"cv_max_rel\": 0.05, ...}")
    p.add_argument("--out", metavar="DIR", default="rfb-compare", help="report folder (default ./rfb-compare)")
    p.add_argument("--no-plots", action="store_true", help="the report without PNG plots")
    a = p.parse_args(argv)
    try:
        metrics = compare(a.a, a.b, a.tolerances, a.out, plot=not a.no_plots)
    except ResultsError as e:
        print("rfb-compare: error: %s" % e, file=sys.stderr)
        return 2
    for m in metrics:
        print(m.line())
    failed = [m.name for m in metrics if m.passed is False]
    print("rfb-compare: %s; report %s" % ("all compared metrics hold" if not failed else "FAILS " + ", ".join(failed),
                                         os.path.join(a.out, "report.md")))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
