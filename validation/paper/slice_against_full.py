#!/usr/bin/python3
"""The paper's whole RFB (cases/rfb-paper: 30000 particles, depth 51 mm, front and back covers)
against the reduced periodic slice the figures use (cases/rfb-reduced: 3529 particles, 6 mm),
both at 1.8 u_mf, 5 s of coating, at 10 G or (--G) 20 or 40 G: what the slice changes. The whole
vessel at 10 G is also the paper's headline case; at every G the whole vessel's operating point is
asserted as in Fig. 10 (drop 0.9-1.3x the weight at the vessel's rate, under 1 % of the particles
within 5 mm of the filter, bubble cells in the bed region). Reported beside each other: the share
of the bed in the spray zone, Cv(t) and never coated, both circulation-time estimators, the drop
against the load of the bed as it turns and the bed's mean lead over the vessel; and rfb-compare's
report of the two results folders (validation/results/paper/slice_against_full/;
at 20 and 40 G the result is slice_against_full_G20, _G40). The slice runs are Fig. 10's seed-1
runs (the same folders).

Cost: the whole vessel took 194-258 s per simulated second on 2 ranks here (10-40 G, 2026-12-24/25),
plus a 2 s spin-up (about 5 min); run it in pieces with --piece-minutes (each call continues from
the last checkpoint).

  validation/paper/slice_against_full.py [--quick] [--G 10|20|40] [--end 5.3] [--np 2] [--piece-minutes M]"""
import json
import os
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import paper_runs as pr  # noqa: E402


def zone_share(folder):
    """Mean share of the particles inside the spray zone over the coating time (fix spray/coating's
    inZone column over the particle count)."""
    data, _ = pr.coating(folder)
    with open(os.path.join(folder, "results", "manifest.json")) as f:
        n = json.load(f)["particles"]
    return float(np.mean(data["inZone"]) / n), n


def main():
    p = pr.parser(__doc__)
    p.add_argument("--np", type=int, default=2, help="ranks of the whole-vessel run (default 2)")
    p.add_argument("--G", type=int, default=10, choices=(10, 20, 40),
                   help="the centrifugal acceleration in units of g, Fig. 10's (default 10: the headline case)")
    a = p.parse_args()
    G = a.G
    stem = "slice_against_full" if G == 10 else f"slice_against_full_G{G}"
    runs = {"slice": pr.rfb(f"rfb-G{G}-1.8umf", G, 1.8, a.end, a.quick),
            "whole": pr.rfb(f"rfb-full-G{G}-1.8umf", G, 1.8, a.end, a.quick, full=True, extra=["--np", str(a.np)])}
    stats, series, rows = {}, {}, []
    for name, folder in runs.items():
        data, spray_on = pr.coating(folder)
        t = data["time"] - spray_on
        series[name] = (t, data["Cv"])
        for ti, ci, ui in zip(t, data["Cv"], data["uncoatedFraction"]):
            rows.append([name, f"{ti:.5g}", f"{ci:.6g}", f"{ui:.6g}"])
        exact, paper = pr.circulation_times(folder)
        share, n = zone_share(folder)
        stats[name] = dict(op=pr.operating_point(folder), cv=float(data["Cv"][-1]), uncoated=float(data["uncoatedFraction"][-1]),
                           exact=exact, paper=paper, share=share, n=n, period=pr.period(folder))
    s, w = stats["slice"], stats["whole"]
    op = w["op"]
    items = [
        pr.item(f"whole vessel {G} G, 1.8 u_mf: bed drop / weight (t >= 0.5 s) in 0.9-1.3", f"{op['drop_over_weight']:.3f}",
                0.9 <= op["drop_over_weight"] <= 1.3, note=f"slice {s['op']['drop_over_weight']:.3f}"),
        pr.item(f"whole vessel {G} G: drop / load of the bed as it turns, and the bed's mean lead over the vessel (its "
                "particles' mean tangential velocity relative to it; whole / slice)",
                f"{op['drop_over_turning_load']:.3f} / {s['op']['drop_over_turning_load']:.3f}; "
                f"{op['lead']:+.3f} / {s['op']['lead']:+.3f} m/s", True, note="reported"),
        pr.item(f"whole vessel {G} G: particles within 5 mm of the filter below 1 % at every dump",
                f"at most {100 * op['near_filter_max']:.2f} %", op["near_filter_max"] < 0.01,
                note=f"slice at most {100 * s['op']['near_filter_max']:.2f} %"),
        pr.item(f"whole vessel {G} G: bubble cells (eps > 0.8) in the bed region r > 48 mm",
                f"{100 * op['bubble_share']:.1f} % (mean, t >= 0.5 s)", op["bubble_share"] > 0,
                note=f"slice {100 * s['op']['bubble_share']:.1f} %"),
        pr.item("share of the bed in the spray zone, mean over the coating time (whole / slice)",
                f"{w['share']:.4f} / {s['share']:.4f} (ratio {w['share'] / s['share']:.2f})", True, note="reported"),
        pr.item("Cv at the end of the coating time (whole / slice)", f"{w['cv']:.3f} / {s['cv']:.3f}", True, note="reported"),
        pr.item("never coated at the end (whole / slice)", f"{w['uncoated']:.4f} / {s['uncoated']:.4f}", True, note="reported"),
        # the paper's text gives the RFB's circulation time at 10 G only (0.68 s, with Fig. 13)
        pr.item("mean circulation time, paper's estimator (whole / slice), s",
                f"{w['paper']['mean_s']:.3f} / {s['paper']['mean_s']:.3f} ({w['paper']['mean_over_period']:.2f} / "
                f"{s['paper']['mean_over_period']:.2f} vessel periods)", True,
                paper=pr.PAPER_CIRCULATION["RFB 10 G"] if G == 10 else None,
                note="reported"),
        pr.item("mean circulation time, exact per-step statistic (whole / slice), s", f"{w['exact']:.3f} / {s['exact']:.3f}",
                True, note="reported"),
    ]
    # Cv(t) of the two on the slice's coating times
    t_s, cv_s = series["slice"]
    t_w, cv_w = series["whole"]
    common = (t_s >= 0.1) & (t_s <= t_w[-1])
    if common.any():
        rel = np.abs(np.interp(t_s[common], t_w, cv_w) / cv_s[common] - 1)
        items.append(pr.item("Cv(t): whole against slice, RMS and max relative difference (t >= 0.1 s)",
                             f"{np.sqrt(np.mean(rel ** 2)):.3f} / {rel.max():.3f}", True, note="reported"))
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for name, (t, cv) in series.items():
        ax[0].plot(t, cv, label=f"{name} ({stats[name]['n']} particles)")
        ax[1].plot(t, cv ** 2 * t, label=name)
    ax[0].set_yscale("log"); ax[0].set_xlabel("coating time (s)"); ax[0].set_ylabel("Cv of C_m (eq. 19)")
    ax[0].set_title(f"RFB {G} G, 1.8 u_mf: whole vessel against the slice"); ax[0].legend()
    ax[1].set_xlabel("coating time (s)"); ax[1].set_ylabel("Cv^2 t (s)"); ax[1].set_title("renewal check"); ax[1].legend()
    fig.tight_layout(); pr.save_figure(fig, f"{pr.out_dir(a.quick)}/{stem}.png", dpi=120)
    # rfb-compare's referee report of the two results folders (exit 1 when a metric differs: reported here)
    compare_dir = os.path.join(pr.out_dir(a.quick), stem)
    # paths relative to the repository root, run from there: the committed report names no machine's folders
    r = subprocess.run(["/usr/bin/python3", "-m", "rfbcoating.compare",
                        os.path.relpath(os.path.join(runs["whole"], "results"), pr.ROOT),
                        os.path.relpath(os.path.join(runs["slice"], "results"), pr.ROOT),
                        "--out", os.path.relpath(compare_dir, pr.ROOT)], cwd=pr.ROOT,
                       env=dict(os.environ, PYTHONPATH=os.path.join(pr.ROOT, "python")), capture_output=True, text=True)
    if r.returncode not in (0, 1):
        sys.exit(f"slice_against_full: rfb-compare failed ({r.returncode}): {r.stderr.strip()}")
    verdicts = [l for l in r.stdout.splitlines() if l.strip()]
    items.append(pr.item("rfb-compare, whole vessel against the slice", (verdicts[-1] if verdicts else "?"), True,
                         note=f"reported; the report is in validation/results/paper/{stem}/"))
    sys.exit(pr.write_result(stem, items, rows, ["bed", "time", "cv", "never_coated"], a.quick, sys.argv, runs))


if __name__ == "__main__":
    main()
