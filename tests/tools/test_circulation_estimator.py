#!/usr/bin/python3
"""The paper's circulation estimator (rfbcoating.circulation) against hand-built C_m(t)
series whose passes and circulation times are known, and its dump reader against a dump
written here (a snapshot cut by a stopped run is dropped, another particle set refused)."""
import os
import sys
import tempfile

import numpy as np

from rfbcoating import circulation
from rfbcoating.liggghts import DumpError

DT = 1.5e-3  # s between samples


def series(passes, samples=1000):
    """C_m sampled every DT for a particle in the zone during the given (first, last) sample ranges."""
    cm = np.zeros(samples)
    for first, last in passes:
        cm[first:last + 1] += 1
    return np.cumsum(cm)


def check(condition, message):
    if not condition:
        sys.exit("FAIL: " + message)
    print("ok: " + message)


def main():
    times = np.arange(1000) * DT
    # two passes 100 samples apart: one interval of (200 - 110) DT from the last growth to the next
    one = series([(100, 110), (200, 205)])
    iv = circulation.circulation_intervals(times, one[:, None])
    check(len(iv) == 1 and abs(iv[0] - 90 * DT) < 1e-12, f"one interval of 90 samples: {iv}")
    # a re-entry 5 samples (7.5 ms) after leaving is merged at the 10 ms gap, counted at a 5 ms gap
    skim = series([(100, 110), (115, 118), (300, 301)])
    merged = circulation.circulation_intervals(times, skim[:, None], gap=0.01)
    check(len(merged) == 1 and abs(merged[0] - (300 - 118) * DT) < 1e-12, f"re-entry merged: {merged}")
    split = circulation.circulation_intervals(times, skim[:, None], gap=0.005)
    check(len(split) == 2 and abs(split[0] - 5 * DT) < 1e-12, f"re-entry kept at a 5 ms gap: {split}")
    # gap 0: consecutive growing samples are still one pass
    check(len(circulation.circulation_intervals(times, one[:, None], gap=0.0)) == 1, "consecutive samples are one pass")
    # population summary: two particles, one never in the zone
    both = np.stack([one, np.zeros(1000)], axis=1)
    s = circulation.summary(times, both, period=0.15)
    check(abs(s["gap_s"] - 0.015) < 1e-15, f"default gap a tenth of the period: {s['gap_s']}")
    check(s["intervals"] == 1 and s["never_in_zone"] == 1 and abs(s["mean_over_period"] - 90 * DT / 0.15) < 1e-12,
          f"summary: {s}")
    # the dump reader: sorted by id, times from the step, a cut last snapshot dropped
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "tracked.txt")
        with open(path, "w") as f:
            for step, values in ((100, (0, 5)), (200, (3, 5)), (300, (4, 9))):
                f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
                        f"ITEM: ATOMS id f_spray[1]\n7 {values[1]}\n3 {values[0]}\n")
            f.write("ITEM: TIMESTEP\n400\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
                    "ITEM: ATOMS id f_spray[1]\n7 9")
        t, cms, ids = circulation.read_tracked(path, 1.5e-5)
        check(list(ids) == [3, 7] and np.allclose(t, [0, 1.5e-3, 3e-3]) and cms[2].tolist() == [4, 9],
              f"reader: ids {ids}, times {t}, last {cms[-1]}")
        with open(path, "a") as f:
            f.write("\nITEM: TIMESTEP\n500\n")  # a run stopped while writing a header
        t, cms, ids = circulation.read_tracked(path, 1.5e-5)
        check(len(t) == 3, f"a snapshot cut in its header is dropped: {len(t)} snapshots")
        bad = os.path.join(work, "other.txt")
        with open(bad, "w") as f:
            for step, pid in ((100, 3), (200, 4)):
                f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
                        f"ITEM: ATOMS id f_spray[1]\n{pid} 1\n")
        try:
            circulation.read_tracked(bad, 1.5e-5)
            refused = ""
        except DumpError as e:
            refused = str(e)
        check("other particles" in refused and bad in refused, f"another particle set is refused: {refused!r}")
    print("passed")


if __name__ == "__main__":
    main()
