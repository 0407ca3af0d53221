#!/usr/bin/python3
"""What the bag filter's wall model changes in a coupled run: the default (`--filter-wall lab`, the
primitive cylinder of fix wall/gran/turning) against the model before it (`lab-mesh`, the 240-gon
turned by move/mesh), both at rest in the lab (docs/design.md#bag-filter-and-distributor).

Measured where the filter matters most, at the operating points whose beds reach it: 10 G and
40 G at 2.1 u_mf (Figs. 9 and 8: 3-4 % and about 19 % of the particles within 5 mm of the filter).
Each mesh run starts from the bed (and so the cone) of the default run (the seed-1 runs of the figures,
validation/paper/), so only the filter's wall differs. A bed is chaotic: the difference is read
against the spread of the same statistics between default runs from beds that differ only by
the seed of their initial velocities (--seeds, default 3). Compared, over [--from, --end]: the
bed drop, the inner bed radius, Cv(t) (RMS relative difference), both circulation times
(validation/coupled_frame_equivalence.py, whose statistics these are), and the largest share of
the particles within 5 mm of the filter at a dump. A statistic passes when
|mesh - default| <= --factor x max_k |seed k - default| (default 3, as the frame equivalence).
Writes validation/results/filter_wall/effect.{json,csv} (validation/run/paper-quick/filter_wall_effect.*
with --quick).

Exit 0: all pass; 1: one fails; 2: a run failed. --quick: 0.6 s runs at 10 G only, evaluated and
written, nothing asserted.

  validation/filter_wall_effect.py [--end 5.3] [--from 0.5] [--factor 3] [--seeds 3] [--quick]"""
import os
import sys

from coupled_frame_equivalence import cv_rms, parse_against_seeds, statistics
from paper import paper_runs as pr

POINTS = ((10, 2.1), (40, 2.1))
COMPARED = (("drop_pa", "bed pressure drop, time mean (Pa)"),
            ("inner_radius_m", "inner bed radius, 10th percentile, time mean (m)"),
            ("near_filter", "largest share of the particles within 5 mm of the filter at a dump"),
            ("circulation_exact_s", "mean circulation time, exact per-step statistic (s)"),
            ("circulation_paper_s", "mean circulation time, paper's estimator (s)"),
            ("cv_end", "Cv at the end"))


def measured(folder, t_from, t_end):
    s = statistics(folder, t_from, t_end)
    s["near_filter"] = pr.operating_point(folder, t_from)["near_filter_max"]
    return s


def main():
    a, end, t_from, seeds = parse_against_seeds(pr.parser(__doc__, seeds=True))
    items, rows, folders = [], [], {}
    for G, m in (POINTS[:1] if a.quick else POINTS):
        name = f"rfb-G{G}-{m}umf"  # the figures' runs (Fig. 9 at 10 G, Fig. 8 at 40 G)
        default = pr.rfb(name, G, m, a.end, a.quick)
        # the same bed, so the driver gives it the same cone
        mesh = pr.rfb(f"filter-mesh-G{G}-{m}umf", G, m, a.end, a.quick, extra=["--filter-wall", "lab-mesh"])
        runs = {"default": default, "mesh": mesh}
        for k in seeds[1:]:
            runs[f"seed{k}"] = pr.rfb(name, G, m, a.end, a.quick, seed=k)
        folders.update({f"G{G}-{m}umf-{k}": os.path.relpath(v, pr.ROOT) for k, v in runs.items()})
        s = {k: measured(v, t_from, end) for k, v in runs.items()}
        others = [k for k in s if k.startswith("seed")]
        where = f"{G} G, {m} u_mf"
        for key, label in COMPARED:
            ref, new = s["default"][key], s["mesh"][key]
            diff, spread = abs(new - ref), max(abs(s[o][key] - ref) for o in others)
            rows.append([G, m, key, ref, new, ";".join("%.6g" % s[o][key] for o in others), diff, spread])
            items.append(pr.item(f"{where}: {label}",
                                 f"default {ref:.5g}, lab-mesh {new:.5g} (difference {diff:.3g}); "
                                 + ", ".join(f"seed {o[4:]} {s[o][key]:.5g}" for o in others)
                                 + f" (largest difference {spread:.3g})", diff <= a.factor * spread))
        mesh_cv = cv_rms(s["default"]["_cv"], s["mesh"]["_cv"])
        by_seed = [cv_rms(s["default"]["_cv"], s[o]["_cv"]) for o in others]
        rows.append([G, m, "cv_rms_relative", 0, mesh_cv, ";".join("%.6g" % v for v in by_seed), mesh_cv, max(by_seed)])
        items.append(pr.item(f"{where}: Cv(t), RMS relative difference over the common coating times",
                             f"lab-mesh {mesh_cv:.3f}; " + ", ".join(f"seed {o[4:]} {v:.3f}" for o, v in zip(others, by_seed)),
                             mesh_cv <= a.factor * max(by_seed)))
    d = (os.path.join(pr.ROOT, "validation", "run", "paper-quick") if a.quick
         else os.path.join(pr.ROOT, "validation", "results", "filter_wall"))
    result = {"command": pr.command_line(sys.argv), "commit": pr.git_commit(), "date": pr.datetime.date.today().isoformat(),
              "window_s": [t_from, end], "factor": a.factor, "seeds": seeds, "run_version": pr.RUN_VERSION,
              "runs": folders, "quick": a.quick, "items": items}
    return pr.write_study(d, "effect" if not a.quick else "filter_wall_effect",
                          ["G", "u0_over_umf", "statistic", "default", "lab_mesh", "other_seeds", "abs_mesh_minus_default",
                           "largest_abs_seed_minus_default"], rows, result, a.quick)

if __name__ == "__main__":
    sys.exit(main())
