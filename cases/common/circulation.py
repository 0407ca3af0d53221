#!/usr/bin/python3
"""Circulation time the way the paper measured it (Nakamura et al. 2006, Fig. 11 and the text
around it): the coating mass C_m(t) of 100 randomly chosen particles, sampled at an output
interval; a particle is in the spray zone during a sampling interval in which its C_m grew, and
its circulation time is the time from leaving the zone (the last sample of a pass in which C_m
grew) to the next increase of C_m (docs/design.md#circulation-time).

Re-entries within `gap` seconds are merged into one pass: a particle that skims the edge of the
cone leaves and re-enters it within a few samples, which is one pass of the spray for the
coating, not a circulation through the bed. The default gap is a tenth of the vessel period
(16 ms at 10 G, 7.8 ms at 40 G; 10 ms for a bed that does not turn): in the frame the cone sweeps
the bed once per period, so a genuine circulation away from the zone and back takes a sizeable
part of one, while a skim lasts a few 1.5 ms samples; `sensitivity` reports the mean for other
gaps so that the choice can be judged on each run.

The samples come from the coupled cases' dump `tracked.txt` (LIGGGHTS `dump custom` of the
group `tracked`: id and f_spray[1] = C_m, every `trackEvery` DEM steps; see
cases/common/rfb_cfd/DEM/in.liggghts), or from any (times, C_m) arrays.

  circulation.py RUN_DIR [--gap 0.01] [--period T]    prints the estimator for a run folder
"""
import argparse
import math
import os
import sys

import numpy as np

DEFAULT_GAP = 0.01  # s, for a bed that does not turn
GAP_PER_PERIOD = 0.1  # of the vessel period, for a rotating bed


def default_gap(period):
    return GAP_PER_PERIOD * period if period else DEFAULT_GAP


def read_tracked(path, dt):
    """Times (s, from the first sample) and C_m (samples x particles, columns in id order) of a
    LIGGGHTS text dump with columns id and C_m. Snapshots with another particle set are refused."""
    steps, rows, ids = [], [], None
    with open(path) as f:
        lines = f.read().split("\n")
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            if k + 9 > len(lines):
                break  # a header cut by a run that stopped: keep the complete snapshots
            step = int(lines[k + 1])
            count = int(lines[k + 3])
            header = lines[k + 8].split()[2:]
            block = lines[k + 9:k + 9 + count]
            try:
                data = np.array([[float(x) for x in line.split()] for line in block], ndmin=2)
                complete = len(block) == count and data.shape[1] == len(header)
            except ValueError:
                complete = False
            if not complete:  # cut by a run that stopped: keep the complete snapshots before it
                print(f"circulation: {path}: snapshot at step {step} is incomplete; {len(steps)} complete "
                      "snapshots kept", file=sys.stderr)
                break
            order = np.argsort(data[:, header.index("id")])
            these = data[order, header.index("id")].astype(int)
            if ids is None:
                ids = these
            elif not np.array_equal(ids, these):
                sys.exit(f"{path}: snapshot at step {step} holds other particles than the first")
            cm_column = [c for c in header if c != "id"][0]
            steps.append(step)
            rows.append(data[order, header.index(cm_column)])
            k += 9 + count
        else:
            k += 1
    if len(steps) < 2:
        sys.exit(f"{path}: fewer than two complete snapshots")
    times = (np.array(steps) - steps[0]) * dt
    return times, np.array(rows), ids


def passes(times, cm, gap=DEFAULT_GAP):
    """Passes through the zone of one particle: (entry, exit) sample times, where entry is the
    first sample whose C_m grew and exit the last of the pass; passes less than `gap` apart merged."""
    grew = np.nonzero(np.diff(cm) > 0)[0] + 1  # sample k: C_m grew between k-1 and k
    out = []
    for k in grew:
        t = times[k]
        if out and (t - out[-1][1] <= gap or k - 1 == out[-1][2]):
            out[-1] = (out[-1][0], t, k)
        else:
            out.append((t, t, k))
    return [(entry, leave) for entry, leave, _ in out]


def circulation_intervals(times, cms, gap=DEFAULT_GAP):
    """All circulation intervals (s) of the particles (columns of cms): leaving the zone to the next
    increase of C_m."""
    intervals = []
    for j in range(cms.shape[1]):
        p = passes(times, cms[:, j], gap)
        intervals += [b[0] - a[1] for a, b in zip(p, p[1:])]
    return np.array(intervals)


def summary(times, cms, gap=None, period=None):
    """Mean and median circulation time, their count, and per vessel period when given; the gap
    defaults to default_gap(period)."""
    gap = default_gap(period) if gap is None else gap
    iv = circulation_intervals(times, cms, gap)
    out = {"gap_s": gap, "particles": int(cms.shape[1]), "intervals": int(len(iv)),
           "sampling_s": float(np.median(np.diff(times))),
           "mean_s": float(iv.mean()) if len(iv) else math.nan,
           "median_s": float(np.median(iv)) if len(iv) else math.nan,
           "never_in_zone": int(sum(1 for j in range(cms.shape[1]) if cms[-1, j] <= cms[0, j]))}
    if period:
        out["period_s"] = period
        out["mean_over_period"] = out["mean_s"] / period
        out["median_over_period"] = out["median_s"] / period
    return out


def sensitivity(times, cms, gaps=(0.0, 0.005, 0.01, 0.02, 0.05)):
    return {g: summary(times, cms, g)["mean_s"] for g in gaps}


def run_value(run, key):
    """A number of a run's constant/couplingProperties (the first numeric entry of that name)."""
    for line in open(os.path.join(run, "constant", "couplingProperties")):
        words = line.split("//")[0].replace(";", " ").split()
        if len(words) > 1 and words[0] == key:
            try:
                return float(words[1])
            except ValueError:
                continue
    return None


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", help="run folder of a coupled case (VTK-particles/tracked.txt)")
    p.add_argument("--gap", type=float, default=None,
                   help="merge re-entries within this time, s (default: a tenth of the vessel period)")
    a = p.parse_args()
    path = os.path.join(a.run, "VTK-particles", "tracked.txt")
    if not os.path.exists(path):
        sys.exit(f"circulation.py: {path} not found (a run of the coupled RFB/FB drivers writes it)")
    dt, omega = run_value(a.run, "demTimeStep"), run_value(a.run, "vesselOmega")
    if dt is None:
        sys.exit(f"circulation.py: {a.run}/constant/couplingProperties: no demTimeStep")
    times, cms, _ = read_tracked(path, dt)
    a.period = 2 * math.pi / omega if omega else None
    s = summary(times, cms, a.gap, a.period)
    print(" ".join(f"{k} {v:.6g}" if isinstance(v, float) else f"{k} {v}" for k, v in s.items()))
    print("mean by gap: " + ", ".join(f"{g:g} s: {m:.4g} s" for g, m in sensitivity(times, cms).items()))


if __name__ == "__main__":
    main()
