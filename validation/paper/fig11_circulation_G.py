#!/usr/bin/python3
"""Paper Fig. 11: mean circulation time against G (1.8 u_mf) with its least-squares line.
Asserted: it falls with G, by both estimators: the exact per-step statistic of fix spray/coating
(every re-entry) and the paper's (100 tracked particles, rfbcoating.circulation). With one seed:
the least-squares slope < 0; with several (--seeds, default 3), the slope fitted to every run
must lie below zero by more than twice its standard error. Reported: each against the paper's
0.68 s at 10 G, and divided by the vessel period. Uses the runs of fig10_cv_G.py (made when missing).

  validation/paper/fig11_circulation_G.py [--quick] [--end 5.3] [--seeds 3]"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

import paper_runs as pr  # noqa: E402
from fig10_cv_G import GS, runs_for  # noqa: E402
from rfbcoating import circulation  # noqa: E402


def main():
    p = pr.parser(__doc__, seeds=True)
    a = p.parse_args()
    seeds = pr.seeds_of(a)
    runs = runs_for(a.quick, a.end, seeds)
    rows, gs, exact, paper = [], [], [], []
    for (G, k), folder in runs.items():
        e, s = pr.circulation_times(folder)
        gs.append(G); exact.append(e); paper.append(s["mean_s"])
        rows.append([G, k, f"{e:.5g}", f"{s['mean_s']:.5g}", f"{s['median_s']:.5g}", f"{s['period_s']:.5g}",
                     f"{e / s['period_s']:.4g}", f"{s['mean_over_period']:.4g}", s["intervals"]])
    items = []
    fig, ax = plt.subplots(figsize=(6, 4))
    for name, values in (("every DEM step (exact)", exact), ("paper's estimator", paper)):
        fit = stats.linregress(gs, values)
        if len(seeds) > 1:
            holds, note = fit.slope + 2 * fit.stderr < 0, f"{len(gs)} runs ({len(seeds)} seeds); standard error {fit.stderr:.3g} s/G"
        else:
            holds, note = fit.slope < 0, "one seed: the sign only"
        items.append(pr.item(f"mean circulation time falls with G ({name}): least-squares slope", f"{fit.slope:.3g} s/G",
                             holds, paper="falls with G", note=note))
        ax.plot(gs, values, "o", label=name)
        ax.plot(GS, [fit.slope * g + fit.intercept for g in GS], ":")
    for G in GS:
        folder = runs[G, 1]
        times, cms, _ = circulation.read_tracked(os.path.join(folder, "VTK-particles", "tracked.txt"),
                                                    pr.case_value(folder, "demTimeStep"))
        by_gap = circulation.sensitivity(times, cms)
        items.append(pr.item(f"paper's estimator at {G} G against the merge gap (the default is a tenth of the "
                             f"period, {1e3 * circulation.default_gap(pr.period(folder)):.1f} ms)",
                             ", ".join(f"{1e3 * g:g} ms: {m:.3f} s" for g, m in by_gap.items()), True, note="reported"))
    ten = [v for g, v in zip(gs, paper) if g == 10]
    value = f"{np.mean(ten):.3f}" + (f" +- {np.std(ten, ddof=1):.3f} ({len(ten)} seeds)" if len(ten) > 1 else "")
    items.append(pr.item("mean circulation time at 10 G, paper's estimator (s)", value, True,
                         paper=pr.PAPER_CIRCULATION["RFB 10 G"],
                         note=f"ratio ours/paper {np.mean(ten) / pr.PAPER_CIRCULATION['RFB 10 G']:.2f}; reported, not asserted"))
    ax.set_xlabel("G"); ax.set_ylabel("mean circulation time (s)"); ax.set_title("Fig. 11: RFB 1.8 u_mf, reduced slice")
    ax.axhline(pr.PAPER_CIRCULATION["RFB 10 G"], color="k", ls="--", lw=0.8, label="paper, 10 G: 0.68 s")
    ax.legend(fontsize=8); fig.tight_layout(); pr.save_figure(fig, f"{pr.out_dir(a.quick)}/fig11.png", dpi=120)
    sys.exit(pr.write_result("fig11", items, rows, ["G", "seed", "exact_mean_s", "paper_mean_s", "paper_median_s", "period_s",
                                                     "exact_over_period", "paper_over_period", "intervals"],
                             a.quick, sys.argv, {f"{G}G" + (f"-seed{k}" if k > 1 else ""): f for (G, k), f in runs.items()}))


if __name__ == "__main__":
    main()
