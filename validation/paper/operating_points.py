#!/usr/bin/python3
"""The operating points of the paper's RFB runs in one table: for each G and gas velocity of
Figs. 8-10 (seed 1, the reduced slice, 5 s of coating), u0, the bed's drop against its weight at
the vessel's rate and against its load as it turns (with how far it runs ahead of the vessel),
the most particles within 5 mm of the bag filter at a dump, the bubble cells of the bed region,
Cv and the never-coated share at the end, and both circulation times. It runs nothing new when
the figure scripts have made their runs (it reuses them; missing ones are made). Writes
operating_points.csv and operating_points.md (with the command, commit and date) beside the
figures' results, for cases/rfb-reduced/README.md to point at instead of copying numbers.

  validation/paper/operating_points.py [--quick] [--end 5.3]"""
import csv
import datetime
import os
import sys

import paper_runs as pr

POINTS = ((10, 1.5), (10, 1.8), (10, 2.1), (20, 1.8), (40, 1.8), (40, 2.1))
HEADER = ["G", "u0_over_umf", "u0_m_s", "drop_over_weight", "drop_over_turning_load", "lead_m_s",
          "near_filter_max", "bubble_share", "cv_end", "never_coated_end", "circulation_exact_s",
          "circulation_paper_s", "circulation_paper_periods"]


def row(G, multiple, folder):
    op = pr.operating_point(folder)
    data, _ = pr.coating(folder)
    exact, paper = pr.circulation_times(folder)
    return [G, multiple, pr.case_value(folder, "superficialVelocity"), op["drop_over_weight"],
            op["drop_over_turning_load"], op["lead"], op["near_filter_max"], op["bubble_share"],
            float(data["Cv"][-1]), float(data["uncoatedFraction"][-1]),
            exact, paper["mean_s"], paper["mean_s"] / pr.period(folder)]


def main():
    a = pr.parser(__doc__).parse_args()
    names = {(10, 1.5): "rfb-G10-1.5umf", (10, 1.8): "rfb-G10-1.8umf", (10, 2.1): "rfb-G10-2.1umf",
             (20, 1.8): "rfb-G20-1.8umf", (40, 1.8): "rfb-G40-1.8umf", (40, 2.1): "rfb-G40-2.1umf"}
    rows = [row(G, m, pr.rfb(names[G, m], G, m, a.end, a.quick)) for G, m in POINTS]
    out = pr.out_dir(a.quick)
    stamp = (f"Made by `{pr.command_line(sys.argv)}` at commit {pr.git_commit()} on {datetime.date.today()} "
             f"(run version {pr.RUN_VERSION}).")
    with open(os.path.join(out, "operating_points.csv.tmp"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(HEADER)
        w.writerows([[f"{v:.6g}" if isinstance(v, float) else v for v in r] for r in rows])
    lines = ["# The operating points of the paper's RFB runs", "", stamp, "",
             "Reduced slice, serial, seed 1 of each; 5.3 s runs with the spray on from 0.3 s. The weight is the "
             "fully fluidized drop (1 - 0.4)(rho_p - rho_f) omega^2 (R^2 - 0.048^2)/2 at the vessel's rate; the "
             "turning load is the same at the rate the bed turns (rfbcoating.bed_load), the lead how far the bed "
             "runs ahead of the vessel. Drops over t >= 0.5 s; the filter share is the most at any dump; bubble "
             "cells (eps > 0.8) in r > 48 mm, mean over the write times from 0.5 s.", "",
             "| G | u0 / u_mf | u0 (m/s) | drop / weight | drop / turning load | lead (m/s) | most within 5 mm of the filter "
             "| bubble cells | Cv at the end | never coated | circulation time: exact / paper's estimator |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r[0]} | {r[1]} | {r[2]:.3f} | {r[3]:.3f} | {r[4]:.3f} | {r[5]:+.3f} | {100 * r[6]:.2f} % "
                     f"| {100 * r[7]:.1f} % | {r[8]:.3f} | {100 * r[9]:.2f} % | {r[10]:.3f} s / {r[11]:.3f} s "
                     f"({r[12]:.2f} periods) |")
    with open(os.path.join(out, "operating_points.md.tmp"), "w") as f:
        f.write("\n".join(lines) + "\n")
    for name in ("operating_points.csv", "operating_points.md"):
        os.replace(os.path.join(out, name + ".tmp"), os.path.join(out, name))
    print("\n".join(lines))
    print(f"operating_points: wrote {out}/operating_points.csv and .md")


if __name__ == "__main__":
    main()
