#!/usr/bin/python3
"""Paper Fig. 10: Cv(t) at 1.8 u_mf for 10, 20 and 40 G, each from --seeds beds (default 3).
Asserted: Cv at the end falls with G by more than twice the standard error of the seed means
(rfbcoating.trends.falls), and at each G the operating point of the seed-1 run is a bubbling annular bed
(drop 0.9-1.3x the weight, under 1 % of the particles within 5 mm of the filter, bubble cells in
the bed region). Also fig11 (mean circulation time against G) reads these runs.

  validation/paper/fig10_cv_G.py [--quick] [--end 5.3] [--seeds 3]"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import paper_runs as pr  # noqa: E402

GS = (10, 20, 40)


def runs_for(quick, end, seeds):
    """{(G, seed): run folder}, seed by seed within each G."""
    return {(G, k): pr.rfb(f"rfb-G{G}-1.8umf", G, 1.8, end, quick, seed=k) for G in GS for k in seeds}


def main():
    p = pr.parser(__doc__, seeds=True)
    a = p.parse_args()
    seeds = pr.seeds_of(a)
    runs = runs_for(a.quick, a.end, seeds)
    rows, final = [], {}
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    colours = dict(zip(GS, ("C0", "C1", "C2")))
    for (G, k), folder in runs.items():
        data, spray_on = pr.coating(folder)
        t = data["time"] - spray_on  # coating time
        for ti, ci, ui in zip(t, data["Cv"], data["uncoatedFraction"]):
            rows.append([G, k, f"{ti:.5g}", f"{ci:.6g}", f"{ui:.6g}"])
        style = dict(color=colours[G], lw=1.5 if k == 1 else 0.7, label=f"{G} G" if k == 1 else None)
        ax.plot(t, data["Cv"], **style)
        ax2.plot(t, data["Cv"] ** 2 * t, **style)
        final[G, k] = (data["Cv"][-1], data["uncoatedFraction"][-1])
    value, holds, note = pr.falls([f"{G} G" for G in GS], [[final[G, k][0] for k in seeds] for G in GS])
    items = [pr.item("Cv at the end falls with G (10 > 20 > 40 G)", value, holds, paper="falls with G", note=note)]
    for G in GS:
        never = max(final[G, k][1] for k in seeds)
        items.append(pr.item(f"never coated at the end, {G} G", f"{never:.4f}" + (" (largest of the seeds)" if len(seeds) > 1 else ""),
                             never < 0.01, note="below 1 %: the whole bed reaches the zone"))
        op = pr.operating_point(runs[G, 1])
        items.append(pr.item(f"operating point {G} G, 1.8 u_mf: bed drop / weight (t >= 0.5 s) in 0.9-1.3",
                             f"{op['drop_over_weight']:.3f}", 0.9 <= op["drop_over_weight"] <= 1.3,
                             note=op["turning_note"]))
        items.append(pr.item(f"operating point {G} G: particles within 5 mm of the filter below 1 % at every dump",
                             f"at most {100 * op['near_filter_max']:.2f} %", op["near_filter_max"] < 0.01))
        items.append(pr.item(f"operating point {G} G: bubble cells (eps > 0.8) in the bed region r > 48 mm",
                             f"{100 * op['bubble_share']:.1f} % (mean, t >= 0.5 s)", op["bubble_share"] > 0))
    ax.set_xlabel("coating time (s)"); ax.set_ylabel("Cv of C_m (eq. 19)"); ax.set_yscale("log")
    ax.set_title("Fig. 10: RFB 1.8 u_mf, reduced slice" + (f" ({len(seeds)} seeds)" if len(seeds) > 1 else "")); ax.legend()
    ax2.set_xlabel("coating time (s)"); ax2.set_ylabel("Cv^2 t (s)"); ax2.set_title("renewal check")
    fig.tight_layout(); pr.save_figure(fig, f"{pr.out_dir(a.quick)}/fig10.png", dpi=120)
    sys.exit(pr.write_result("fig10", items, rows, ["G", "seed", "time", "cv", "never_coated"], a.quick, sys.argv,
                             {f"{G}G" + (f"-seed{k}" if k > 1 else ""): f for (G, k), f in runs.items()}))


if __name__ == "__main__":
    main()
