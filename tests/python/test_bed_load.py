#!/usr/bin/python3
"""rfbcoating.bed_load.turning_bed against hand values: a bed turning with the vessel (at rest
in the rotating frame, or co-rotating in the lab) needs sum m omega^2 / (2 pi L); a bed running
ahead by v relative to the vessel needs sum m (omega + v / r)^2 / (2 pi L)."""
import math
import unittest

from rfbcoating.bed_load import turning_bed

OMEGA, DEPTH, RHO, RADIUS, FILTER = 40.0, 0.006, 1373.0, 0.001, 0.02
MASS = RHO * 4.0 / 3.0 * math.pi * RADIUS ** 3
PLACES = [(0.05, 0.0), (0.0, -0.03), (-0.04 * math.sqrt(0.5), 0.04 * math.sqrt(0.5)), (0.024, 0.0)]


def particles(velocity):
    return [dict(x=x, z=z, vx=vx, vz=vz, radius=RADIUS) for (x, z), (vx, vz) in zip(PLACES, map(velocity, PLACES))]


class TurningBed(unittest.TestCase):
    def check_with_the_vessel(self, load):
        expected = len(PLACES) * MASS * OMEGA ** 2 / (2 * math.pi * DEPTH)
        self.assertAlmostEqual(load["full"] / expected, 1.0, places=12)
        self.assertAlmostEqual(load["at_vessel_rate"] / expected, 1.0, places=12)
        self.assertAlmostEqual(load["slip"], 0.0, places=12)

    def test_at_rest_in_the_rotating_frame(self):
        self.check_with_the_vessel(turning_bed(particles(lambda p: (0.0, 0.0)), OMEGA, OMEGA, DEPTH, RHO, FILTER))

    def test_co_rotating_in_the_lab(self):
        # omega x r about +y: (w z, 0, -w x), as make_initial_bed.py --corotate
        rows = particles(lambda p: (OMEGA * p[1], -OMEGA * p[0]))
        self.check_with_the_vessel(turning_bed(rows, 0.0, OMEGA, DEPTH, RHO, FILTER))

    def test_running_ahead_of_the_vessel(self):
        ahead = 0.25  # m/s along e_theta = (z, 0, -x) / r in the rotating frame
        rows = particles(lambda p: (ahead * p[1] / math.hypot(*p), -ahead * p[0] / math.hypot(*p)))
        load = turning_bed(rows, OMEGA, OMEGA, DEPTH, RHO, FILTER)
        expected = sum(MASS * (OMEGA + ahead / math.hypot(x, z)) ** 2 for x, z in PLACES) / (2 * math.pi * DEPTH)
        self.assertAlmostEqual(load["full"] / expected, 1.0, places=12)
        self.assertAlmostEqual(load["slip"], ahead, places=12)

    def test_share_near_the_filter(self):
        load = turning_bed(particles(lambda p: (0.0, 0.0)), OMEGA, OMEGA, DEPTH, RHO, FILTER)
        self.assertEqual(load["near_filter"], 0.25)  # r = 0.024 < 0.02 + 0.005

    def test_no_particles(self):
        with self.assertRaises(ValueError):
            turning_bed([], OMEGA, OMEGA, DEPTH, RHO, FILTER)


if __name__ == "__main__":
    unittest.main()
