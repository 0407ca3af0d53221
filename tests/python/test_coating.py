#!/usr/bin/python3
"""rfbcoating.coating against hand values: Cv = population std / mean (paper eq. 19, as
coupling/CoatingStatistics.cpp), 0 with nothing coated; the never-coated fraction."""
import math
import unittest

from rfbcoating import coating


class HandValues(unittest.TestCase):
    def test_cv_is_population_std_over_mean(self):
        # C_m = 0, 1, 2, 3: mean 1.5, population variance (2.25 + 0.25 + 0.25 + 2.25) / 4 = 1.25
        self.assertAlmostEqual(coating.cv([0, 1, 2, 3]), math.sqrt(1.25) / 1.5, places=15)

    def test_cv_of_equal_coatings_is_zero(self):
        self.assertEqual(coating.cv([4.0] * 10), 0.0)

    def test_cv_is_zero_before_anything_is_coated(self):
        self.assertEqual(coating.cv([0, 0, 0]), 0.0)

    def test_never_coated_counts_exact_zeros(self):
        self.assertEqual(coating.never_coated([0, 0, 1e-12, 5]), 0.5)

    def test_rows_per_sample(self):
        rows = coating.coating_rows([0.0, 0.1], [[0, 0], [2, 4]])
        self.assertEqual(rows[0], (0.0, 0.0, 0.0, 1.0))
        self.assertEqual(rows[1], (0.1, 1.0 / 3.0, 3.0, 0.0))


if __name__ == "__main__":
    unittest.main()
