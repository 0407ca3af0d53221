#!/usr/bin/python3
"""What the reduced slice (cases/rfb-reduced: a 6 mm periodic slice, 3529 particles) changes
against the paper's whole vessel (cases/rfb-paper: 0.051 m deep with covers, 30000 particles), at
10 G, 1.8 u_mf: the share of the bed in the spray zone, Cv(t) and the never-coated fraction at
matched coating times, and the mean circulation time by both estimators. A measurement, reported
(the items hold by construction); the slice is what the figures' default runs use.

  validation/paper/slice_against_full.py [--quick] [--full-end 2.3] [--np 2]"""
import argparse
import os
import sys

import numpy as np

import paper_runs as pr  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    pr.quick_argument(p)
    p.add_argument("--full-end", type=float, default=2.3, help="simulated time of the whole-vessel run, s")
    p.add_argument("--np", type=int, default=2)
    a = p.parse_args()
    reduced = pr.rfb("rfb-G10-1.8umf", 10, 1.8, 5.3, a.quick)
    full = pr.rfb("rfb-full-G10-1.8umf", 10, 1.8, a.full_end, a.quick, full=True, extra=["--np", str(a.np)])
    series = {}
    for name, folder in (("slice", reduced), ("full", full)):
        data, spray_on = pr.coating(folder)
        series[name] = (data["time"] - spray_on, data, folder)
    t_end = min(series["slice"][0][-1], series["full"][0][-1])
    items, rows = [], []
    for name, (t, data, folder) in series.items():
        keep = t <= t_end + 1e-9
        particles = len(pr.coating_snapshots(folder)[-1][1])
        share = float(np.mean(data["inZone"][keep]) / particles)
        cv, never = float(data["Cv"][keep][-1]), float(data["uncoatedFraction"][keep][-1])
        exact = float(data["meanCirculationTime"][keep][-1])
        times, cms, _ = pr.circulation.read_tracked(os.path.join(folder, "VTK-particles", "tracked.txt"),
                                                    pr.case_value(folder, "demTimeStep"))
        origin_to_end = pr.case_value(folder, "coatStart", 0.0) + t_end
        paper = pr.circulation.summary(times[times <= origin_to_end + 1e-9], cms[times <= origin_to_end + 1e-9],
                                       period=pr.period(folder))
        rows.append([name, particles, f"{t_end:.4g}", f"{share:.5g}", f"{cv:.5g}", f"{never:.5g}",
                     f"{exact:.5g}", f"{paper['mean_s']:.5g}"])
        items.append(pr.item(f"{name} ({particles} particles): share of the bed in the zone (mean), Cv and never "
                             f"coated at {t_end:.2f} s of coating, mean circulation time exact / paper's (s)",
                             f"{100 * share:.2f} %, {cv:.3f}, {never:.4f}, {exact:.3f} / {paper['mean_s']:.3f}", True,
                             note="reported"))
    sys.exit(pr.write_result("slice_against_full", items, rows,
                             ["variant", "particles", "coating_time", "zone_share", "cv", "never_coated",
                              "circulation_exact_s", "circulation_paper_s"], a.quick, sys.argv,
                             {"slice": reduced, "full": full}))


if __name__ == "__main__":
    main()
