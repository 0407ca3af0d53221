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

The samples come from the coupled cases' dump `tracked.txt` (read_tracked, from
rfbcoating.liggghts), or from any (times, C_m) arrays. Command line: cases/common/circulation.py.
"""
import math
import sys

import numpy as np

from . import coating
from .liggghts import read_snapshots
from .liggghts import read_tracked  # noqa: F401  (the tracked particles' dump, for the estimator)

DEFAULT_GAP = 0.01  # s, for a bed that does not turn
GAP_PER_PERIOD = 0.1  # of the vessel period, for a rotating bed


def default_gap(period):
    return GAP_PER_PERIOD * period if period else DEFAULT_GAP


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


def interval_rows(times, cms, ids, gap=DEFAULT_GAP):
    """Rows (id, interval) of rfb-results/1's circulation.csv: every completed circulation of
    each particle (columns of cms in the order of ids)."""
    rows = []
    for j, i in enumerate(ids):
        p = passes(times, cms[:, j], gap)
        rows += [(int(i), float(b[0] - a[1])) for a, b in zip(p, p[1:])]
    return rows


def tracked_rows(path, time_of_step, gap=DEFAULT_GAP):
    """(particles_cm rows (time, id, cm), circulation rows (id, interval)) of rfb-results/1 from a
    tracked-particle dump (time_of_step: a snapshot's step to its time on the run's clock). A run
    shorter than two samples (one every trackEvery DEM steps) has no circulation interval: its
    samples are kept, no interval is made, and it says so on stderr (no sample: no rows)."""
    steps, rows, ids = read_snapshots(path, minimum=0)
    if len(steps) < 2:
        print("%s: %d complete snapshot(s) of the tracked particles, too short a run for a circulation "
              "interval: circulation.csv is empty" % (path, len(steps)), file=sys.stderr)
        if not steps:
            return [], []
    times = np.array([time_of_step(s) for s in steps], dtype=float)
    cms = np.array(rows)
    intervals = interval_rows(times, cms, ids, gap) if len(steps) >= 2 else []
    return coating.particles_rows(times, ids, cms), intervals
