#!/usr/bin/python3
"""cases/fb-dpmfoam/post.py's first-entry windows (--first-entries) against a hand-made run: four
particles sampled every 0.1 s, a cone with its apex at z = 0.1 m pointing down (height 0.1 m,
half-angle 45 deg: inside where |x| <= 0.1 - z), the settled bed's surface at 0.05 m.
  A enters the zone at 0.3 s and stays; B enters at 0.7 s; C never does; D rises at 0.4 m/s at
  x = -0.08 m (outside the cone) through z = 0.04 m (below the bed surface + 10 mm) at 0.1 s, then is above it.
Windows of 0.5 s from the spray start 0: (0, 0.5] has A's first entry, A's 3 zone samples and D's
one rising sample at x = -0.08; (0.5, 1.0] has B's first entry, 5 + 4 zone samples, no rising one.
The shares never coated at each window's start and end and the share that stays within 5 mm are
checked too. A --window of 0 is refused with its message before any run is read."""
import importlib.util
import math
import os
import unittest

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
spec = importlib.util.spec_from_file_location("fb_post", os.path.join(ROOT, "cases", "fb-dpmfoam", "post.py"))
post = importlib.util.module_from_spec(spec)
spec.loader.exec_module(post)


class FirstEntryWindows(unittest.TestCase):
    def test_hand_made_run(self):
        times = np.round(np.arange(0.0, 1.0001, 0.1), 10)
        out, inside_at = [0.5, 0.0, 0.05], [0.0, 0.0, 0.05]
        frames = np.zeros((len(times), 4, 3))
        for k, t in enumerate(times):
            frames[k, 0] = inside_at if t >= 0.3 - 1e-9 else out
            frames[k, 1] = inside_at if t >= 0.7 - 1e-9 else out
            frames[k, 2] = out
            frames[k, 3] = [-0.08, 0.0, min(0.4 * t, 0.08)] if t < 0.25 else [0.5, 0.0, 0.08]
        cone = {"apex": [0.0, 0.0, 0.1], "axis": [0.0, 0.0, -1.0], "height": 0.1, "half_angle_deg": 45.0}
        cms, inside = post.coating_mass(times, frames, cone, 0.0)
        rows = post.first_entry_windows(times, frames, cms, inside, 0.05, 0.0, 0.5)
        self.assertEqual(len(rows), 2)
        (a0, a1, new, zone, rising, mean_x, right, never_start, never_end, still), second = rows
        self.assertEqual((a0, a1, new, zone, rising), (0.0, 0.5, 1, 3, 1))
        self.assertAlmostEqual(mean_x, -0.08, places=15)
        self.assertEqual(right, 0.0)
        # never coated: all four at 0, B, C, D at 0.5 s, C, D at 1.0 s; still (< 5 mm): B and C in
        # the first window (A and D move), A, C and D in the second (B moves in)
        self.assertEqual((never_start, never_end, still), (1.0, 0.75, 0.5))
        self.assertEqual(second[:5], (0.5, 1.0, 1, 9, 0))
        self.assertTrue(math.isnan(second[5]) and math.isnan(second[6]))
        self.assertEqual(second[7:], (0.75, 0.5, 0.75))

    def test_short_last_window_is_dropped(self):
        times = np.round(np.arange(0.0, 0.9001, 0.1), 10)  # ends 0.1 s short of the second window
        frames = np.full((len(times), 1, 3), 0.5)
        cone = {"apex": [0.0, 0.0, 0.1], "axis": [0.0, 0.0, -1.0], "height": 0.1, "half_angle_deg": 45.0}
        cms, inside = post.coating_mass(times, frames, cone, 0.0)
        self.assertEqual(len(post.first_entry_windows(times, frames, cms, inside, 0.05, 0.0, 0.5)), 1)

    def test_window_must_be_positive(self):
        with self.assertRaises(SystemExit) as e:
            post.main(["no-such-run", "--first-entries", "fe.csv", "--window", "0"])
        self.assertEqual(str(e.exception.code), "post.py: --window must be > 0, got 0")


if __name__ == "__main__":
    unittest.main()
