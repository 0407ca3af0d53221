#!/usr/bin/python3
"""Coupled RFB in the lab frame against the rotating frame, as statistics (reduced slice, 10 G,
1.8 u_mf, the default operating point; docs/design.md#frames).

A bed is chaotic: two runs that differ in the last bit differ in detail, so the two frames are
compared as statistics, against the spread of the same statistics between rotating-frame runs
whose spun-up beds differ only by the random seed of their initial velocities (the seed runs of
validation/paper/fig10_cv_G.py at 10 G, --seeds, default 3). Compared, over the coupled time [--from, --end]:
  1. bed pressure drop, time mean;
  2. inner bed radius, time mean of the 10th percentile of the particle radii (text dumps);
  3. Cv(t) of the coating mass: RMS of the relative difference over the common coating times;
  4. mean circulation time at the end, by the exact per-step statistic and by the paper's
     estimator (100 tracked particles, rfbcoating.circulation).
A statistic passes when |lab - rotating| <= --factor x max_k |seed k - rotating| (default 3):
the frames agree within the scatter that a different bed of the same statistics shows. Writes
validation/results/coupled_frame_equivalence.{json,csv} (or validation/run/... with --quick).

--voidage divided runs both frames and their seeds with the divided voidage instead of the
default centre method (runs frames-{rotating,lab}-divided[-seed<k>], --end long, from the same
beds and cone), into coupled_frame_equivalence_divided.{json,csv}. It tells whether a frame
difference is the centre method's: in the lab frame the whole bed crosses the fixed cells at the
vessel's speed, and each crossing moves a whole particle volume from one cell to the next
(docs/verification-coupling.md#the-lab-frame-bed-runs-further-ahead-than-the-rotating-frame-bed).
--lab-walls primitive runs the lab frame with the exact turning cylinder (fix wall/gran/turning)
instead of the turned 240-gon (frames-lab-primitive, from its own spun-up bed), into
coupled_frame_equivalence[_divided]_labprimitive.{json,csv}.
Exit 0: all pass; 1: one fails; 2: a run failed. With --quick a study: it asserts nothing (the
statistics are evaluated and written, but short runs show no trend; only a failed run fails).

  validation/coupled_frame_equivalence.py [--end 3.3] [--from 0.5] [--factor 3] [--seeds 3]
                                          [--voidage centre|divided] [--lab-walls move|primitive] [--quick]"""
import os
import sys

import numpy as np

from paper import paper_runs as pr
from rfbcoating import circulation
from rfbcoating.liggghts import read_dump


def statistics(folder, t_from, t_end):
    """The compared statistics of one run, over coupled times [t_from, t_end]."""
    rows = [l.split() for l in open(os.path.join(folder, "postProcessing", "pressureDrop.dat")) if not l.startswith("#")]
    t = np.array([float(r[0]) for r in rows]); dp = np.array([float(r[1]) for r in rows])
    window = (t >= t_from) & (t <= t_end)
    dt = pr.case_value(folder, "demTimeStep")
    dumps = sorted((int(f.split("_")[1].split(".")[0]), f) for f in os.listdir(os.path.join(folder, "VTK-particles"))
                   if f.startswith("particles_") and f.endswith(".txt") and "final" not in f)
    inner = []
    for step, name in dumps:
        time = (step - dumps[0][0]) * dt
        if t_from <= time <= t_end:
            d = read_dump(os.path.join(folder, "VTK-particles", name))
            inner.append(np.percentile(np.hypot(d["x"], d["z"]), 10))
    data, spray_on = pr.coating(folder)
    origin = pr.case_value(folder, "clockOrigin", 0.0)
    keep = data["time"] - origin <= t_end + 1e-9
    coating_time = data["time"][keep] - spray_on
    times, cms, _ = circulation.read_tracked(os.path.join(folder, "VTK-particles", "tracked.txt"), dt)
    cut = times <= t_end + 1e-9
    paper = circulation.summary(times[cut], cms[cut], period=pr.period(folder))
    return {"drop_pa": float(dp[window].mean()), "inner_radius_m": float(np.mean(inner)),
            "circulation_exact_s": float(data["meanCirculationTime"][keep][-1]),
            "circulation_paper_s": paper["mean_s"], "cv_end": float(data["Cv"][keep][-1]),
            "_cv": (coating_time, data["Cv"][keep])}


def cv_rms(a, b):
    """RMS relative difference of two Cv(t) series on the common coating times (b interpolated)."""
    ta, ca = a
    tb, cb = b
    common = (ta >= max(ta[0], tb[0])) & (ta <= min(ta[-1], tb[-1]))
    return float(np.sqrt(np.mean(((np.interp(ta[common], tb, cb) - ca[common]) / ca[common]) ** 2)))


def parse_against_seeds(p):
    """--from and --factor added to the parser p, then parsed: (args, end, t_from, seeds) of a
    comparison read against the seed spread (quick: the quick runs' window; always two seeds or
    more, since the spread needs a second bed)."""
    p.add_argument("--from", dest="t_from", type=float, default=0.5, help="start of the compared window, s")
    p.add_argument("--factor", type=float, default=3.0, help="tolerance in units of the seed-to-seed difference")
    a = p.parse_args()
    seeds = pr.seeds_of(a)
    return (a, pr.QUICK_END if a.quick else a.end, 0.3 if a.quick else a.t_from,
            seeds if len(seeds) >= 2 else [1, 2])


def main():
    p = pr.parser(__doc__, end=False, seeds=True)
    p.add_argument("--end", type=float, default=3.3, help="coupled simulated time of each run, s")
    p.add_argument("--voidage", choices=["centre", "divided"], default="centre",
                   help="voidage method of all runs (default centre: the rotating runs are Fig. 10's)")
    p.add_argument("--lab-walls", choices=["move", "primitive"], default="move",
                   help="the lab frame's vessel: the turned 240-gon (default) or the exact turning cylinder")
    a, end, t_from, seeds = parse_against_seeds(p)
    # the rotating runs are the 10 G runs of validation/paper/fig10_cv_G.py (longer: cut to the
    # window); the lab run takes their spray cone, so that only the frame or the bed differs
    # (with --voidage divided runs of their own, as long as the window)
    if a.voidage == "centre":
        name, rot_end, extra, lab_name = "rfb-G10-1.8umf", pr.RFB_END, [], "frames-lab"
    else:
        name, rot_end, extra, lab_name = "frames-rotating-divided", end, ["--voidage", "divided"], "frames-lab-divided"
    rotating = pr.rfb(name, 10, 1.8, rot_end, a.quick, extra=extra)
    options = ["--G", "10", "--umf-multiple", "1.8", "--end", repr(end),
               "--cone-height", "%g" % pr.case_value(rotating, "coneHeight")] + extra
    runs = {"rotating": rotating,
            "lab": pr.run_case(lab_name + ("-primitive" if a.lab_walls == "primitive" else ""), "rfb-reduced/Allrun",
                               options + ["--frame", "lab"] + (["--lab-walls", "primitive"] if a.lab_walls == "primitive" else []),
                               a.quick)}
    for k in seeds[1:]:
        runs[f"seed{k}"] = pr.rfb(name, 10, 1.8, rot_end, a.quick, seed=k, extra=extra)
    s = {k: statistics(v, t_from, end) for k, v in runs.items()}
    others = [f"seed{k}" for k in seeds[1:]]
    items, rows = [], []
    for key, label in (("drop_pa", "bed pressure drop, time mean (Pa)"),
                       ("inner_radius_m", "inner bed radius, 10th percentile, time mean (m)"),
                       ("circulation_exact_s", "mean circulation time, exact per-step statistic (s)"),
                       ("circulation_paper_s", "mean circulation time, paper's estimator (s)")):
        rot, lab = s["rotating"][key], s["lab"][key]
        frames, spread = abs(lab - rot), max(abs(s[o][key] - rot) for o in others)
        rows.append([key, rot, lab, ";".join("%.6g" % s[o][key] for o in others), frames, spread])
        items.append(pr.item(label, f"rotating {rot:.5g}, lab {lab:.5g} (difference {frames:.3g}); "
                             + ", ".join(f"seed {o[4:]} {s[o][key]:.5g}" for o in others)
                             + f" (largest difference {spread:.3g})", frames <= a.factor * spread))
    frames_cv = cv_rms(s["rotating"]["_cv"], s["lab"]["_cv"])
    by_seed = [cv_rms(s["rotating"]["_cv"], s[o]["_cv"]) for o in others]
    rows.append(["cv_rms_relative", 0, frames_cv, ";".join("%.6g" % v for v in by_seed), frames_cv, max(by_seed)])
    items.append(pr.item("Cv(t): RMS relative difference over the common coating times",
                         f"lab {frames_cv:.3f}; " + ", ".join(f"seed {o[4:]} {v:.3f}" for o, v in zip(others, by_seed)),
                         frames_cv <= a.factor * max(by_seed)))
    d = os.path.join(pr.ROOT, "validation", "run", "paper-quick") if a.quick else os.path.join(pr.ROOT, "validation", "results")
    stem = "coupled_frame_equivalence" + ("" if a.voidage == "centre" else "_" + a.voidage) \
        + ("_labprimitive" if a.lab_walls == "primitive" else "")
    result = {"command": pr.command_line(sys.argv), "commit": pr.git_commit(),
              "date": pr.datetime.date.today().isoformat(), "window_s": [t_from, end], "factor": a.factor, "seeds": seeds,
              "voidage": a.voidage, "lab_walls": a.lab_walls, "run_version": pr.runs.run_version(["--voidage", a.voidage]), "runs": {k: os.path.relpath(v, pr.ROOT) for k, v in runs.items()},
              "quick": a.quick, "items": items}
    return pr.write_study(d, stem, ["statistic", "rotating", "lab", "other_seeds", "abs_lab_minus_rotating",
                                    "largest_abs_seed_minus_rotating"], rows, result, a.quick)

if __name__ == "__main__":
    sys.exit(main())
