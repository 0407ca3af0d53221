#!/usr/bin/python3
"""Paper Fig. 13: the conventional fluidized bed (FB, 1 G) against the RFB (10 G), both at
1.8 u_mf. Asserted: Cv_FB above Cv_RFB at every common coating time (from 0.1 s on: the first
samples hold a handful of entries), and the ratio of the mean circulation times FB/RFB (the
paper's estimator) within a factor 1.5 of the paper's 2.43/0.68 = 3.6. Reported: each mean
against the paper's absolute value. Default: the reduced slices (FB 10 s, RFB 5 s of coating);
--full: the paper's whole vessel and box (hours: cases/rfb-paper and cases/fb-paper, each on 2 ranks;
run it in pieces with --piece-minutes, each call continuing from the last checkpoint), written as
fig13_full.* beside the slices' fig13.*.

  validation/paper/fig13_fb_against_rfb.py [--quick] [--full] [--fb-end 10.8] [--rfb-end 5.3]"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import paper_runs as pr  # noqa: E402

PAPER_RATIO = pr.PAPER_CIRCULATION["FB"] / pr.PAPER_CIRCULATION["RFB 10 G"]


def main():
    p = pr.parser(__doc__, end=False)
    p.add_argument("--full", action="store_true", help="the whole vessel and box instead of the slices")
    p.add_argument("--fb-end", type=float, default=pr.FB_END)
    p.add_argument("--rfb-end", type=float, default=pr.RFB_END)
    a = p.parse_args()
    variant = "full" if a.full else "reduced"
    if a.full or a.fb_end != pr.FB_END:
        fb_options = ["--full" if a.full else "--reduced", "--umf-multiple", "1.8",
                      "--end", repr(pr.QUICK_END if a.quick else a.fb_end)] + (["--np", "2"] if a.full else [])
        fb = pr.run_case(f"fb-{variant}-1.8umf", "fb-paper/Allrun", fb_options, a.quick)
    else:
        fb = pr.fb(a.quick)  # the run Figs. 6/7/12 draw too
    if a.full:
        rfb = pr.rfb("rfb-full-G10-1.8umf", 10, 1.8, a.rfb_end, a.quick, full=True, extra=["--np", "2"])
    else:
        rfb = pr.rfb("rfb-G10-1.8umf", 10, 1.8, a.rfb_end, a.quick)
    series, circ, rows = {}, {}, []
    for name, folder in (("FB", fb), ("RFB 10 G", rfb)):
        data, spray_on = pr.coating(folder)
        series[name] = (data["time"] - spray_on, data["Cv"])
        exact, paper = pr.circulation_times(folder)
        circ[name] = (exact, paper)
        for t, cv in zip(*series[name]):
            rows.append([name, f"{t:.5g}", f"{cv:.6g}"])
    t_fb, cv_fb = series["FB"]
    t_rfb, cv_rfb = series["RFB 10 G"]
    common = (t_rfb >= 0.1) & (t_rfb <= t_fb[-1])
    above = np.interp(t_rfb[common], t_fb, cv_fb) > cv_rfb[common]
    ratio = circ["FB"][1]["mean_s"] / circ["RFB 10 G"][1]["mean_s"]
    items = [pr.item("Cv_FB above Cv_RFB at every common coating time (>= 0.1 s)",
                     f"{int(above.sum())} of {int(common.sum())} times", bool(above.all()), paper="above at every time"),
             pr.item("circulation time ratio FB/RFB (paper's estimator), within x1.5 of the paper's",
                     f"{ratio:.2f}", PAPER_RATIO / 1.5 <= ratio <= PAPER_RATIO * 1.5, paper=f"{PAPER_RATIO:.2f}")]
    for name in ("FB", "RFB 10 G"):
        exact, paper = circ[name]
        items.append(pr.item(f"mean circulation time, {name} (s): paper's estimator / exact per-step",
                             f"{paper['mean_s']:.3f} / {exact:.3f} ({paper['mean_over_period']:.2f} vessel periods)"
                             if name != "FB" else f"{paper['mean_s']:.3f} / {exact:.3f}", True,
                             paper=pr.PAPER_CIRCULATION[name],
                             note=f"ratio ours/paper {paper['mean_s'] / pr.PAPER_CIRCULATION[name]:.2f}; reported, not asserted"))
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(t_fb, cv_fb, label="FB, 1 G"); ax.plot(t_rfb, cv_rfb, label="RFB, 10 G")
    ax.set_yscale("log"); ax.set_xlabel("coating time (s)"); ax.set_ylabel("Cv of C_m (eq. 19)")
    ax.set_title(f"Fig. 13: FB against RFB, 1.8 u_mf ({variant})"); ax.legend()
    figure = "fig13_full" if a.full else "fig13"  # the whole vessel's result beside the slices'
    fig.tight_layout(); pr.save_figure(fig, f"{pr.out_dir(a.quick)}/{figure}.png", dpi=120)
    sys.exit(pr.write_result(figure, items, rows, ["bed", "time", "cv"], a.quick, sys.argv, {"FB": fb, "RFB": rfb}))


if __name__ == "__main__":
    main()
