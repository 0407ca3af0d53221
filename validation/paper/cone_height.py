#!/usr/bin/python3
"""The spray zone's reach against the paper's circulation time (10 G, 1.8 u_mf, reduced slice).

The paper's cone has its tip on the axis and "conical height ... the same as inner radius of
particle bed" (p. 843): which inner radius, the packed or the fluidized bed's, it does not say.
The drivers' default is the packed one (docs/design.md#spray-cone); the fluidized bed's surface
lies several millimetres further in, so the default cone reaches into the bed and every
particle near the surface passes it once a revolution. This study runs the same operating point
with shorter cones and reports, per height, the circulation time by both estimators (and in
vessel periods), Cv at the end, the share of the bed in the zone, and the fluidized bed's inner
radius (10th percentile of the particle centres' radii over the coating time) for comparison.
It asserts one trend that does not depend on any tuning: the circulation time (paper's
estimator) grows as the cone shortens. The height at which it would meet the paper's 0.68 s is
reported (interpolated), not used anywhere. One more run keeps the default cone at rest in the
rotating frame, turning with the vessel (`--spray-zone vessel`): a particle then enters it only by
moving relative to the vessel, so its circulation time measures the mixing, not the rotation;
reported beside the paper's value.

  validation/paper/cone_height.py [--quick] [--end 2.3] [--heights 0.046,0.044,0.042,0.040,0.038]

Each height is a run cone-h<height> (2 s of coating by default; with --end 5.3 the default
height's run is the seed-1 10 G run of fig10_cv_G.py, reused when complete). Writes cone_height.{csv,json,png} into
validation/results/paper/ (quick mode: validation/run/paper-quick/)."""
import argparse
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import paper_runs as pr  # noqa: E402


END = 2.3  # s: 2 s of coating
HEIGHTS = [0.046, 0.044, 0.042, 0.040, 0.038]  # m, besides the default (the packed inner radius)


def heights_arg(text):
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        values = []
    if len(values) < 2 or any(not 0.02 < v < 0.06 for v in values):
        raise argparse.ArgumentTypeError(
            f"--heights wants two or more heights in m between the filter (0.02) and the wall (0.06), "
            f"comma-separated, got '{text}'")
    return sorted(set(values), reverse=True)


def fluidized_bed(folder):
    """(10th percentile of the particle centres' radii, mean over the dumps after the spray start;
    the number of particles)."""
    values, count = [], 0
    for _, d in pr.coating_dumps(folder):
        values.append(float(np.percentile(np.hypot(d["x"], d["z"]), 10)))
        count = len(d["x"])
    return (float(np.mean(values)) if values else float("nan")), count


def main():
    p = pr.parser(__doc__, end=False)
    p.add_argument("--end", type=float, default=END, help=f"simulated time of the runs, s (default {END}; spray on at 0.3 s)")
    p.add_argument("--heights", type=heights_arg, default=None, metavar="H1,H2,...",
                   help="cone heights in m besides the default (default " + ",".join("%g" % h for h in HEIGHTS) + ")")
    a = p.parse_args()
    if a.end == pr.RFB_END or a.quick:
        default_run = pr.rfb("rfb-G10-1.8umf", 10, 1.8, a.end, a.quick)  # fig10's seed-1 run
        default_height = pr.case_value(default_run, "coneHeight")
    else:
        default_height = float(pr.default_cone_height(10))
        default_run = pr.rfb(f"cone-h{default_height:g}", 10, 1.8, a.end, a.quick,
                             extra=["--cone-height", repr(default_height)])
    others = a.heights if a.heights is not None else (HEIGHTS[:3] if a.quick else HEIGHTS)  # quick: < 10 min
    runs = {default_height: default_run}
    for h in others:
        if abs(h - default_height) > 1e-6:
            runs[h] = pr.rfb(f"cone-h{h:g}", 10, 1.8, a.end, a.quick, extra=["--cone-height", repr(h)])
    rows, table = [], []
    for h in sorted(runs, reverse=True):
        folder = runs[h]
        exact, paper = pr.circulation_times(folder)
        data, _ = pr.coating(folder)
        r10, count = fluidized_bed(folder)
        in_zone = float(np.mean(data["inZone"])) / count if count else float("nan")  # inZone: particles in the cone
        table.append(dict(h=h, exact=exact, paper=paper["mean_s"], period=paper["period_s"], cv=float(data["Cv"][-1]),
                          never=float(data["uncoatedFraction"][-1]), zone=in_zone, r10=r10))
        rows.append([f"{h:.4f}", f"{exact:.5g}", f"{paper['mean_s']:.5g}", f"{paper['median_s']:.5g}",
                     f"{paper['mean_s'] / paper['period_s']:.4g}", f"{data['Cv'][-1]:.5g}",
                     f"{data['uncoatedFraction'][-1]:.5g}", f"{in_zone:.5g}", f"{r10:.5g}"])
    vessel = pr.rfb(f"cone-h{default_height:g}-vessel", 10, 1.8, a.end, a.quick,
                    extra=["--cone-height", repr(default_height), "--spray-zone", "vessel"])
    v_exact, v_paper = pr.circulation_times(vessel)
    v_data, _ = pr.coating(vessel)
    rows.append([f"{default_height:.4f} vessel", f"{v_exact:.5g}", f"{v_paper['mean_s']:.5g}",
                 f"{v_paper['median_s']:.5g}", f"{v_paper['mean_s'] / v_paper['period_s']:.4g}",
                 f"{v_data['Cv'][-1]:.5g}", f"{v_data['uncoatedFraction'][-1]:.5g}", "", ""])
    hs = np.array([t["h"] for t in table]); circ = np.array([t["paper"] for t in table])
    grows = all(circ[k + 1] > circ[k] for k in range(len(circ) - 1))  # heights descending
    target = pr.PAPER_CIRCULATION["RFB 10 G"]
    if circ.max() >= target >= circ.min() and grows:
        meet = f"{np.interp(target, circ, hs) * 1e3:.1f} mm"
    else:
        meet = f"not reached in {hs.min() * 1e3:g}-{hs.max() * 1e3:g} mm (largest {circ.max():.3f} s)"
    items = [pr.item("circulation time (paper's estimator) grows as the cone shortens",
                     ", ".join(f"{t['h'] * 1e3:g} mm: {t['paper']:.3f} s ({t['paper'] / t['period']:.2f} periods)" for t in table),
                     grows, note="shorter cones reach less of the bed"),
             pr.item("exact per-step circulation time against the cone height (reported)",
                     ", ".join(f"{t['h'] * 1e3:g} mm: {t['exact']:.3f} s" for t in table), True, note="reported"),
             pr.item("Cv at the end and never coated against the cone height (reported)",
                     ", ".join(f"{t['h'] * 1e3:g} mm: {t['cv']:.3f}, {100 * t['never']:.2f} %" for t in table), True,
                     note="reported"),
             pr.item("share of the bed in the zone, mean over the coating time (reported)",
                     ", ".join(f"{t['h'] * 1e3:g} mm: {100 * t['zone']:.2f} %" for t in table), True, note="reported"),
             pr.item("fluidized bed's inner radius (10th percentile of the centres, coating time) against the packed "
                     "inner radius, the default height (reported)",
                     f"{np.mean([t['r10'] for t in table]) * 1e3:.1f} mm against {default_height * 1e3:.1f} mm", True,
                     note="reported"),
             pr.item("cone height at which the paper's estimator meets the paper's 0.68 s (interpolated; reported, "
                     "not used)", meet, True, paper=target, note="reported"),
             pr.item(f"the default cone ({default_height * 1e3:g} mm) turning with the vessel: circulation time, paper's "
                     "estimator / exact per-step; Cv and never coated at the end (reported)",
                     f"{v_paper['mean_s']:.3f} s ({v_paper['mean_s'] / v_paper['period_s']:.2f} periods; "
                     f"{v_paper['intervals']} intervals) / {v_exact:.3f} s; Cv {v_data['Cv'][-1]:.3f}, "
                     f"{100 * v_data['uncoatedFraction'][-1]:.2f} %", True, paper=target,
                     note="the zone at rest in the lab is the paper's; reported")]
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    ax.plot(hs * 1e3, circ, "o-", label="paper's estimator")
    ax.plot(hs * 1e3, [t["exact"] for t in table], "s:", label="exact per-step")
    ax.axhline(target, color="k", ls="--", lw=0.8, label=f"paper, 10 G: {target} s")
    ax.plot([default_height * 1e3], [v_paper["mean_s"]], "r^", label="cone turning with the vessel")
    ax.axvline(np.mean([t["r10"] for t in table]) * 1e3, color="gray", lw=0.8, label="fluidized inner radius (p10)")
    ax.set_xlabel("cone height (mm)"); ax.set_ylabel("mean circulation time (s)"); ax.set_yscale("log")
    ax.set_title("RFB 10 G, 1.8 u_mf: spray cone height"); ax.legend(fontsize=8)
    for t in table:
        data, spray_on = pr.coating(runs[t["h"]])
        ax2.plot(data["time"] - spray_on, data["Cv"], label=f"{t['h'] * 1e3:g} mm")
    data, spray_on = pr.coating(vessel)
    ax2.plot(data["time"] - spray_on, data["Cv"], "r--", label=f"{default_height * 1e3:g} mm, turning")
    ax2.set_xlabel("coating time (s)"); ax2.set_ylabel("Cv"); ax2.set_yscale("log"); ax2.legend(fontsize=8)
    fig.tight_layout(); pr.save_figure(fig, f"{pr.out_dir(a.quick)}/cone_height.png", dpi=120)
    sys.exit(pr.write_result("cone_height", items, rows,
                             ["cone_height_m", "exact_mean_s", "paper_mean_s", "paper_median_s", "paper_over_period", "cv",
                              "never_coated", "share_in_zone", "inner_radius_p10_m"],
                             a.quick, sys.argv, {**{f"{h:g}": f for h, f in runs.items()}, "vessel": vessel}))


if __name__ == "__main__":
    main()
