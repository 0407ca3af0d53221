#!/usr/bin/python3
"""Paper Fig. 8: the C_m distribution at 40 G, 2.1 u_mf at several coating times on a normal
probability plot. Asserted at the end: no particle uncoated, and the probability plot straight
(R^2 of C_m against the normal quantiles >= 0.99). Reported, to say where a tail comes from:
the particles that were ever within 5 mm of the bag filter at a dump of the coating time (the
fastest gas, inside the spray cone), their share of the total C_m, and R^2 without them; and the
same plot at 40 G, 1.8 u_mf (Fig. 10's seed-1 run), where our bed stays off the filter: at 2.1 of
the model's own u_mf the gas at r < 21 mm is faster than a particle's terminal velocity there
(rfb-umf's warning), so what bubbles throw inwards is held on the filter in the spray cone.

  validation/paper/fig08_normal_probability.py [--quick] [--end 5.3]"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

import paper_runs as pr  # noqa: E402
from rfbcoating.liggghts import read_dump  # noqa: E402


def near_filter_ids(folder):
    """Ids of the particles within 5 mm of the bag filter at any text dump after the spray start."""
    near = pr.case_value(folder, "filterRadius") + 0.005
    ids = set()
    for _, d in pr.coating_dumps(folder):
        ids.update(int(i) for i in d["id"][np.hypot(d["x"], d["z"]) < near])
    return ids


def final_by_id(folder):
    """(ids, C_m) of the last text dump, sorted by id."""
    d = read_dump(pr.text_dumps(folder)[-1][1])
    order = np.argsort(d["id"])
    return d["id"][order].astype(int), d["f_spray[1]"][order]


def main():
    p = pr.parser(__doc__)
    a = p.parse_args()
    folder = pr.rfb("rfb-G40-2.1umf", 40, 2.1, a.end, a.quick)
    snaps = pr.coating_snapshots(folder)
    picks = [snaps[int(k * (len(snaps) - 1) / 4)] for k in range(1, 5)]
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 5))
    rows = []

    def plot(axes, multiple, snapshots):
        result = {}
        for t, cm in snapshots:
            (q, ordered), (slope, intercept, r) = stats.probplot(cm, dist="norm")
            result[t] = r * r
            axes.plot(ordered, q, ".", ms=2, label=f"t = {t:.2f} s (R^2 {r * r:.4f})")
            rows.append([multiple, f"{t:.4g}", f"{cm.mean():.6g}", f"{cm.std():.6g}", f"{cm.std() / cm.mean():.5g}",
                         f"{np.mean(cm == 0):.5g}", f"{r * r:.6f}"])
        return result

    r2 = plot(ax, 2.1, picks)
    t_end, cm_end = picks[-1]
    items = [pr.item("no particle uncoated at the end", f"{int(np.sum(cm_end == 0))} of {len(cm_end)}",
                     np.sum(cm_end == 0) == 0, paper="none uncoated"),
             pr.item("normal probability plot straight at the end (R^2 >= 0.99)", f"{r2[t_end]:.4f}",
                     r2[t_end] >= 0.99, paper="straight")]
    ids, cm = final_by_id(folder)
    held = np.isin(ids, sorted(near_filter_ids(folder)))
    if held.any() and (~held).sum() > 2:
        r_rest = stats.probplot(cm[~held], dist="norm")[1][2]
        items.append(pr.item("particles ever within 5 mm of the bag filter during the coating time: count, share of "
                             "the total C_m, R^2 at the end without them (reported)",
                             f"{int(held.sum())} of {len(ids)}, {100 * cm[held].sum() / cm.sum():.1f} % of C_m, "
                             f"R^2 {r_rest * r_rest:.4f}", True,
                             note=f"their mean C_m {cm[held].mean() / cm[~held].mean():.2f}x the others'; reported"))
    else:
        items.append(pr.item("particles ever within 5 mm of the bag filter during the coating time (reported)",
                             f"{int(held.sum())} of {len(ids)}", True, note="reported"))
    near_max = pr.operating_point(folder)["near_filter_max"]
    items.append(pr.item("operating point 40 G, 2.1 u_mf: particles within 5 mm of the filter at a dump, most (reported)",
                         f"{100 * near_max:.1f} %", True,
                         note="the paper shows an annular bed here; ours is blown onto the filter (see the docstring)"))
    lower = pr.rfb("rfb-G40-1.8umf", 40, 1.8, a.end, a.quick)  # Fig. 10's seed-1 run
    lower_snaps = pr.coating_snapshots(lower)
    lower_r2 = plot(ax2, 1.8, [lower_snaps[int(k * (len(lower_snaps) - 1) / 4)] for k in range(1, 5)])
    lower_end = max(lower_r2)
    lower_cm = lower_snaps[-1][1]
    items.append(pr.item("the same at 40 G, 1.8 u_mf, a bed off the filter: never coated and R^2 at the end (reported)",
                         f"{int(np.sum(lower_cm == 0))} of {len(lower_cm)} uncoated, R^2 {lower_r2[lower_end]:.4f}", True,
                         note=f"particles within 5 mm of the filter at most "
                              f"{100 * pr.operating_point(lower)['near_filter_max']:.2f} %; reported"))
    for axes, title in ((ax, "Fig. 8: RFB 40 G, 2.1 u_mf, reduced slice"), (ax2, "40 G, 1.8 u_mf (bed off the filter)")):
        axes.set_xlabel("C_m (DEM steps in the zone)"); axes.set_ylabel("normal quantile")
        axes.set_title(title); axes.legend(fontsize=8)
    fig.tight_layout(); pr.save_figure(fig, f"{pr.out_dir(a.quick)}/fig08.png", dpi=120)
    sys.exit(pr.write_result("fig08", items, rows, ["u0_over_umf", "time", "mean_cm", "std_cm", "cv", "never_coated", "r2"],
                             a.quick, sys.argv, {"40G-2.1umf": folder, "40G-1.8umf": lower}))


if __name__ == "__main__":
    main()
