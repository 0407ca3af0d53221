#!/usr/bin/python3
"""rfbcoating.trends.falls against hand-made seed sets: one seed orders only; several seeds
assert a step only when it exceeds twice the standard error of the difference of the means."""
import math
import unittest

from rfbcoating.trends import falls


class Falls(unittest.TestCase):
    def test_one_seed_orders_only(self):
        value, holds, note = falls(["a", "b", "c"], [[0.5], [0.4], [0.3]])
        self.assertTrue(holds)
        self.assertEqual(value, "0.500 > 0.400 > 0.300")
        self.assertIn("ordering only", note)
        self.assertFalse(falls(["a", "b"], [[0.4], [0.5]])[1])

    def test_steps_well_beyond_the_spread_hold(self):
        value, holds, note = falls(["10 G", "20 G"], [[0.50, 0.52, 0.48], [0.30, 0.31, 0.29]])
        self.assertTrue(holds)
        self.assertIn("0.500 +- 0.020 > 0.300 +- 0.010", value)
        # standard error of the difference: sqrt(0.02^2 / 3 + 0.01^2 / 3)
        self.assertIn("0.200 vs 2 x %.3f" % math.sqrt((0.02 ** 2 + 0.01 ** 2) / 3), note)
        self.assertIn("ordered in every seed: yes", note)

    def test_a_step_within_the_spread_fails_even_when_the_means_order(self):
        # means 0.50 > 0.48, but the seeds scatter by 0.05: the step is 0.02 against 2 x 0.041
        value, holds, note = falls(["a", "b"], [[0.45, 0.50, 0.55], [0.43, 0.48, 0.53]])
        self.assertFalse(holds)
        self.assertIn("ordered in every seed: yes", note)

    def test_every_step_must_hold(self):
        samples = [[0.60, 0.61, 0.59], [0.40, 0.41, 0.39], [0.39, 0.45, 0.33]]
        self.assertFalse(falls(["a", "b", "c"], samples)[1])
        self.assertTrue(falls(["a", "b"], samples[:2])[1])

    def test_a_seed_out_of_order_is_reported(self):
        note = falls(["a", "b"], [[0.50, 0.60, 0.70], [0.20, 0.65, 0.25]])[2]
        self.assertIn("ordered in every seed: no", note)


if __name__ == "__main__":
    unittest.main()
