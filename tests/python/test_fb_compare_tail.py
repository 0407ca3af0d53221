#!/usr/bin/python3
"""validation/fb_dpmfoam_compare.py's two small rules against hand values:
  spread_tolerances: each metric's tolerance is the largest |difference| over the within-solver
    comparisons (signed differences count by size; a metric n/a everywhere is left out);
  efolding: (t1 - t0) / ln(n0 / n1) of the never-coated share at window boundaries, None when a
    time is not a boundary or the share did not fall."""
import importlib.util
import json
import math
import os
import tempfile
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
spec = importlib.util.spec_from_file_location("fb_compare", os.path.join(ROOT, "validation", "fb_dpmfoam_compare.py"))
fb_compare = importlib.util.module_from_spec(spec)
spec.loader.exec_module(fb_compare)


class SpreadTolerances(unittest.TestCase):
    def test_largest_difference_by_size(self):
        with tempfile.TemporaryDirectory() as tmp:
            files = []
            for k, metrics in enumerate([
                    [{"name": "cv_rms_rel", "difference": 0.05}, {"name": "cm_mean_ratio", "difference": -0.03},
                     {"name": "radial_l1", "difference": None}],
                    [{"name": "cv_rms_rel", "difference": 0.12}, {"name": "cm_mean_ratio", "difference": 0.01},
                     {"name": "radial_l1", "difference": None}]]):
                files.append(os.path.join(tmp, "m%d.json" % k))
                with open(files[-1], "w") as f:
                    json.dump({"metrics": metrics}, f)
            self.assertEqual(fb_compare.spread_tolerances(files), {"cv_rms_rel": 0.12, "cm_mean_ratio": 0.03})


class Efolding(unittest.TestCase):
    def test_hand_values(self):
        boundaries = {0.5: 0.8, 1.0: 0.4, 1.5: 0.4, 2.0: 0.1}
        self.assertAlmostEqual(fb_compare.efolding(boundaries, 0.5, 1.0), 0.5 / math.log(2.0), places=15)
        self.assertAlmostEqual(fb_compare.efolding(boundaries, 1.0, 2.0), 1.0 / math.log(4.0), places=15)
        self.assertIsNone(fb_compare.efolding(boundaries, 1.0, 1.5))  # did not fall
        self.assertIsNone(fb_compare.efolding(boundaries, 0.5, 0.75))  # not a boundary
        self.assertIsNone(fb_compare.efolding({0.5: 0.2, 1.0: 0.0}, 0.5, 1.0))  # nothing left


if __name__ == "__main__":
    unittest.main()
