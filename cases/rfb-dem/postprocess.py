#!/usr/bin/python3
"""Post-processing of one cases/rfb-dem run folder.

Reads  bed_spunup.dump (write_dump after the spin-up), coating.csv (fix spray/coating or the
       stock fallback), log.liggghts, run_info.txt (written by Allrun)
Writes profile.csv    radial solid-fraction profile of the spun-up bed
       coating_cv.png Cv(t) and the never-coated fraction during coating (paper eq. 19, Fig. 9)
       summary.txt / summary.json

The radial solid-fraction profile and the inner bed radius r_in: rfbcoating.bed (its docstring
gives the definitions). Bed thickness = R - r_in.
"""
import argparse
import json
import os
import sys

from rfbcoating import params as paper_params
from rfbcoating.results import save_figure
from rfbcoating.bed import analyse_bed
from rfbcoating.liggghts import loop_times
from rfbcoating.runs import read_fix_coating as read_coating, read_run_info


def plot_cv(coat, t0, png, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t = coat["time"] - t0
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(t, coat["Cv"], "b-", lw=1.5, label="Cv (eq. 19)")
    ax.set_xlabel("coating time [s]")
    ax.set_ylabel("variation coefficient Cv [-]", color="b")
    ax.set_ylim(bottom=0)
    ax.set_xlim(left=0)
    ax.grid(alpha=0.3)
    ax2 = ax.twinx()
    ax2.plot(t, coat["uncoatedFraction"], "r--", lw=1.2, label="never coated")
    ax2.set_ylabel("fraction never coated [-]", color="r")
    ax2.set_ylim(0, 1)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    save_figure(fig, png, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="run folder")
    ap.add_argument("--bin", type=float, default=0.0005, help="radial bin width, m (default d/4)")
    args = ap.parse_args()
    run = args.run
    p = paper_params.read()
    info = read_run_info(run)
    depth = float(info.get("depth", p["depth0"]))
    R = p["R"]

    summary = {k: info[k] for k in info}
    bed = analyse_bed(os.path.join(run, "bed_spunup.dump"), depth, R, args.bin)
    with open(os.path.join(run, "profile.csv"), "w") as f:
        f.write("r_lo,r_hi,r_mid,solid_fraction,solid_volume\n")
        e = bed["edges"]
        for k in range(len(bed["phi"])):
            f.write("%.6g,%.6g,%.6g,%.6g,%.6g\n" % (e[k], e[k + 1], 0.5 * (e[k] + e[k + 1]),
                                                    bed["phi"][k], bed["solid"][k]))
    summary.update({"N": bed["N"], "inner_bed_radius": bed["r_in"], "bed_thickness": R - bed["r_in"],
                    "plateau_solid_fraction": bed["plateau"], "equivalent_inner_radius": bed["r_eq"],
                    "innermost_centre_radius": bed["r_centre_min"], "profile_bin": args.bin})

    loops = loop_times(os.path.join(run, "log.liggghts"))
    if loops:
        summary["wall_spinup_s"] = loops[0][0]
        summary["us_per_particle_step_spinup"] = loops[0][0] * loops[0][1] / max(loops[0][2] * loops[0][3], 1) * 1e6
    if len(loops) > 1:
        summary["wall_coating_s"] = loops[1][0]

    coat = read_coating(os.path.join(run, "coating.csv"))
    if coat is not None:
        t0 = float(info.get("spinup", 0.0))
        last = {k: float(v[-1]) for k, v in coat.items()}
        summary.update({"coating_time": last["time"] - t0, "final_Cv": last["Cv"],
                        "final_mean_Cm": last["meanCoating"], "final_uncoated_fraction": last["uncoatedFraction"],
                        "mean_circulation_time": last["meanCirculationTime"], "zone_entries": last["entries"]})
        title = "RFB DEM only, %s frame, %s G, N = %d" % (info.get("frame", "?"), info.get("G", "?"), bed["N"])
        plot_cv(coat, t0, os.path.join(run, "coating_cv.png"), title)

    with open(os.path.join(run, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1, sort_keys=True)
    lines = ["RFB DEM-only run: %s" % os.path.abspath(run)]
    for k in ["variant", "frame", "N", "G", "omega", "spinup", "coat", "np", "liggghts", "coating_model"]:
        if k in summary:
            lines.append("  %-28s %s" % (k, summary[k]))
    lines.append("spun-up bed (bed_spunup.dump, profile.csv):")
    lines.append("  %-28s %.5f m" % ("inner bed radius (phi_p/2)", bed["r_in"]))
    lines.append("  %-28s %.5f m" % ("bed thickness R - r_in", R - bed["r_in"]))
    lines.append("  %-28s %.4f" % ("plateau solid fraction", bed["plateau"]))
    lines.append("  %-28s %.5f m" % ("equivalent inner radius", bed["r_eq"]))
    lines.append("  %-28s %.5f m" % ("innermost particle centre", bed["r_centre_min"]))
    if coat is not None:
        lines.append("coating (coating.csv, coating_cv.png), no gas:")
        lines.append("  %-28s %.4g s" % ("coating time", summary["coating_time"]))
        lines.append("  %-28s %.4f" % ("final Cv", summary["final_Cv"]))
        lines.append("  %-28s %.4f" % ("never-coated fraction", summary["final_uncoated_fraction"]))
        lines.append("  %-28s %.4g s" % ("mean circulation time", summary["mean_circulation_time"]))
    if loops:
        lines.append("cost:")
        lines.append("  %-28s %.1f s (%.3f us per particle-step x ranks)" % (
            "spin-up loop", summary["wall_spinup_s"], summary["us_per_particle_step_spinup"]))
        if "wall_coating_s" in summary:
            lines.append("  %-28s %.1f s" % ("coating loop", summary["wall_coating_s"]))
    text = "\n".join(lines) + "\n"
    with open(os.path.join(run, "summary.txt"), "w") as f:
        f.write(text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
