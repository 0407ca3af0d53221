#!/usr/bin/python3
"""rfbcoating.lattice: the layers of the ordered initial beds along y (periodic: the lattice
repeats across the period; between covers: centred, clear of them) and the closest centre
distance against all pairs."""
import itertools
import math
import unittest

import numpy as np

from rfbcoating.lattice import layers_y, min_distance

D = 0.002  # m, the paper's particle diameter


def brute_force(points, period_y=None):
    best = math.inf
    shifts = (0.0,) if period_y is None else (-period_y, 0.0, period_y)
    for i, j in itertools.combinations(range(len(points)), 2):
        for s in shifts:
            best = min(best, float(np.linalg.norm(points[i] - points[j] + [0.0, s, 0.0])))
    return best


class LayersY(unittest.TestCase):
    def test_periodic_layers_repeat_across_the_period(self):
        depth, a = 0.0067, 1.1 * D
        ys = layers_y(depth, D, a, 0.05 * D, True)
        self.assertEqual(len(ys), 3)  # floor(6.7 / 2.2)
        gaps = np.diff(np.concatenate([ys, [ys[0] + depth]]))
        np.testing.assert_allclose(gaps, depth / 3, rtol=0, atol=1e-15)
        self.assertAlmostEqual(ys[0], -0.5 * depth + depth / 6, places=15)

    def test_layers_between_covers_are_centred_and_clear(self):
        depth, a, c = 0.01, 1.1 * D, 0.05 * D
        ys = layers_y(depth, D, a, c, False)
        self.assertEqual(len(ys), 4)  # floor((10 - 2 - 0.2) / 2.2) + 1
        np.testing.assert_allclose(ys, (np.arange(4) - 1.5) * a, rtol=0, atol=1e-15)
        self.assertLessEqual(np.abs(ys).max() + 0.5 * D, 0.5 * depth - c)

    def test_too_thin_a_slice_stops(self):
        with self.assertRaises(SystemExit):
            layers_y(0.5 * D, D, 1.1 * D, 0.0, True)
        with self.assertRaises(SystemExit):
            layers_y(0.5 * D, D, 1.1 * D, 0.0, False)


class MinDistance(unittest.TestCase):
    def test_matches_all_pairs(self):
        rng = np.random.default_rng(7)
        points = rng.uniform(0.0, 0.02, size=(150, 3))
        self.assertAlmostEqual(min_distance(points, 0.004), brute_force(points), places=15)

    def test_periodic_images_count(self):
        # two points far apart in y but next to each other across the period
        points = np.array([[0.0, 0.0001, 0.0], [0.0005, 0.0059, 0.0], [0.01, 0.003, 0.01]])
        period = 0.006
        expected = math.hypot(0.0005, 0.0002)
        self.assertAlmostEqual(min_distance(points, 0.001, period), expected, places=15)
        self.assertAlmostEqual(brute_force(points, period), expected, places=15)
        self.assertGreater(min_distance(points, 0.001), 0.005)

    def test_no_pair_near_is_inf(self):
        points = np.array([[0.0, 0.0, 0.0], [0.1, 0.0, 0.0]])
        self.assertEqual(min_distance(points, 0.001), math.inf)


if __name__ == "__main__":
    unittest.main()
