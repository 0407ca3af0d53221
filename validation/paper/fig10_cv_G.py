#!/usr/bin/python3
"""Paper Fig. 10: Cv(t) at 1.8 u_mf for 10, 20 and 40 G. Asserted: Cv at the end falls with G,
and at each G the operating point is a bubbling annular bed (drop 0.9-1.3x the weight, under 1 %
of the particles within 5 mm of the filter, bubble cells in the bed region).
Also fig11 (mean circulation time against G) reads these runs.

  validation/paper/fig10_cv_G.py [--quick] [--end 5.3]"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import paper_runs as pr  # noqa: E402

GS = (10, 20, 40)


def runs_for(quick, end):
    return {G: pr.rfb(f"rfb-G{G}-1.8umf", G, 1.8, end, quick) for G in GS}


def main():
    p = pr.parser(__doc__)
    a = p.parse_args()
    runs = runs_for(a.quick, a.end)
    rows, final = [], {}
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for G, folder in runs.items():
        data, spray_on = pr.coating(folder)
        t = data["time"] - spray_on  # coating time
        for ti, ci, ui in zip(t, data["Cv"], data["uncoatedFraction"]):
            rows.append([G, f"{ti:.5g}", f"{ci:.6g}", f"{ui:.6g}"])
        ax.plot(t, data["Cv"], label=f"{G} G")
        ax2.plot(t, data["Cv"] ** 2 * t, label=f"{G} G")
        final[G] = (data["Cv"][-1], data["uncoatedFraction"][-1])
    cvs = [final[G][0] for G in GS]
    items = [pr.item("Cv at the end falls with G (10 > 20 > 40 G)", " > ".join(f"{c:.3f}" for c in cvs),
                     cvs[0] > cvs[1] > cvs[2], paper="falls with G", note="no seed-to-seed spread measured: ordering only")]
    for G in GS:
        items.append(pr.item(f"never coated at the end, {G} G", f"{final[G][1]:.4f}", final[G][1] < 0.01,
                             note="below 1 %: the whole bed reaches the zone"))
        op = pr.operating_point(runs[G])
        items.append(pr.item(f"operating point {G} G, 1.8 u_mf: bed drop / weight (t >= 0.5 s) in 0.9-1.3",
                             f"{op['drop_over_weight']:.3f}", 0.9 <= op["drop_over_weight"] <= 1.3))
        items.append(pr.item(f"operating point {G} G: particles within 5 mm of the filter below 1 % at every dump",
                             f"at most {100 * op['near_filter_max']:.2f} %", op["near_filter_max"] < 0.01))
        items.append(pr.item(f"operating point {G} G: bubble cells (eps > 0.8) in the bed region r > 48 mm",
                             f"{100 * op['bubble_share']:.1f} % (mean, t >= 0.5 s)", op["bubble_share"] > 0))
    ax.set_xlabel("coating time (s)"); ax.set_ylabel("Cv of C_m (eq. 19)"); ax.set_yscale("log")
    ax.set_title("Fig. 10: RFB 1.8 u_mf, reduced slice"); ax.legend()
    ax2.set_xlabel("coating time (s)"); ax2.set_ylabel("Cv^2 t (s)"); ax2.set_title("renewal check")
    fig.tight_layout(); fig.savefig(f"{pr.out_dir(a.quick)}/fig10.png", dpi=120)
    sys.exit(pr.write_result("fig10", items, rows, ["G", "time", "cv", "never_coated"], a.quick, sys.argv,
                             {f"{G}G": f for G, f in runs.items()}))


if __name__ == "__main__":
    main()
