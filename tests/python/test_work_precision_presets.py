#!/usr/bin/python3
"""validation/work_precision.py's choice of the presets and its table, on hand-made study rows:
fast is the cheapest point of the numerics within two noise floors of the reference; when none
is, the cheapest point cheaper than the paper's whose Cv and exact circulation time are at most
one floor further from the reference than the paper point's; never a point dearer than the paper's
nor a model choice; a failed point gets a row of the table's width; the mean of several runs (the
reference's and the candidates' over three beds); how far two three-bed means of one model differ,
from pairs of points that are one model."""
import importlib.util
import os
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SPEC = importlib.util.spec_from_file_location("work_precision", os.path.join(HERE, "..", "..", "validation", "work_precision.py"))
wp = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(wp)

FLOOR = {k: 0.02 for k in wp.QUANTITIES}


def point(name, cpu, cv, circ):
    r = {"point": name, "options": "--x " + name, "cpu_s": cpu, "speedup_vs_paper": 100.0 / cpu, "failed": False}
    r.update({k: 0.01 for k in wp.QUANTITIES})
    r.update({"cv": cv, "circ_exact": circ})
    return r


class Presets(unittest.TestCase):
    def test_a_point_within_two_floors_is_fast(self):
        rows = [point("paper", 100, 0.10, 0.01), point("near", 80, 0.03, 0.03), point("cheap", 50, 0.09, 0.01)]
        p = wp.presets(rows, FLOOR, 100.0, [400.0])
        self.assertEqual(p["fast"]["point"], "near")
        self.assertIn("within 2 noise floors", p["rule_fast"])

    def test_without_one_the_paper_answer_for_less(self):
        rows = [point("paper", 100, 0.10, 0.01), point("worse", 50, 0.125, 0.01),  # cv > paper + floor
                point("as_good", 70, 0.11, 0.02), point("cheaper_still", 60, 0.115, 0.025),
                point("dearer", 120, 0.05, 0.01), point("lab", 40, 0.10, 0.01)]  # lab: a model choice
        p = wp.presets(rows, FLOOR, 100.0, [400.0])
        self.assertEqual(p["fast"]["point"], "cheaper_still")
        self.assertIn("one noise floor above the paper point's", p["rule_fast"])
        self.assertFalse(p["fast_target_3x_met"])

    def test_a_point_dearer_than_the_paper_is_never_fast(self):
        # within two floors, but dearer: the paper's answer for less is chosen instead
        rows = [point("paper", 100, 0.10, 0.01), point("dear_and_near", 125, 0.03, 0.01), point("cheap", 60, 0.105, 0.02)]
        p = wp.presets(rows, FLOOR, 100.0, [400.0])
        self.assertEqual(p["fast"]["point"], "cheap")
        self.assertLess(p["fast"]["cpu_s"], 100)

    def test_no_floor_no_fast(self):
        p = wp.presets([point("paper", 100, 0.1, 0.01)], {}, 100.0, [400.0])
        self.assertIsNone(p["fast"])


class MeanQuantities(unittest.TestCase):
    def run_q(self, samples, cv, circ, phi):
        t = 0.1 * np.arange(samples)  # the runs' output times, the shorter run's a prefix
        r = np.array([0.04, 0.05, 0.06])
        return {"cv_series": (t, np.full_like(t, cv)), "profile": (r, np.full(3, phi)), "circ_paper": circ,
                "circ_exact": circ, "drop": 1000.0 * circ, "inner_radius": 0.04}

    def test_the_mean_of_runs_up_to_the_shortest(self):
        m = wp.mean_quantities([self.run_q(16, 0.6, 0.1, 0.5), self.run_q(13, 0.8, 0.2, 0.3)])
        t, cv = m["cv_series"]
        self.assertEqual(len(t), 13)
        np.testing.assert_allclose(cv, 0.7)
        np.testing.assert_allclose(m["profile"][1], 0.4)
        self.assertAlmostEqual(m["circ_exact"], 0.15)
        self.assertAlmostEqual(m["drop"], 150.0)

    def test_the_reference_is_the_mean_and_its_floor_the_spread(self):
        qs = [self.run_q(16, 0.6, 0.1, 0.5), self.run_q(16, 0.8, 0.1, 0.5)]
        ref, floor = wp.reference(qs)
        np.testing.assert_allclose(ref["cv"], 0.7)
        # each run 1/7 from the mean; RMS over the runs times n/(n-1) = 2 under the root
        self.assertAlmostEqual(floor["cv"], (0.1 / 0.7) * np.sqrt(2.0))
        self.assertAlmostEqual(floor["circ_exact"], 0.0)


class CandidateRows(unittest.TestCase):
    """candidate_rows on stubbed runs: folder names stand for runs, their quantities and costs are
    made here."""
    def setUp(self):
        self.saved = wp.quantities, wp.cost, wp.failure_reason
        t = 0.1 * np.arange(16)
        r = np.array([0.04, 0.05, 0.06])

        def quantities(folder):
            cv = {"paper-1": 0.60, "paper-2": 0.62, "paper-3": 0.64, "fast-1": 0.70, "fast-2": 0.70, "fast-3": 0.70}[folder]
            return {"cv_series": (t, np.full_like(t, cv)), "profile": (r, np.full(3, 0.5)), "circ_paper": 0.1,
                    "circ_exact": 0.1, "drop": 1000.0, "inner_radius": 0.04}
        wp.quantities = quantities
        wp.cost = lambda folder, options: ({"paper": 90.0, "fast": 30.0}[folder.split("-")[0]] + float(folder[-1]), 0.0)
        wp.failure_reason = lambda name, seed, base: "3529 of 3529 particles were lost"
        self.ref = {"cv_t": t, "cv": np.full_like(t, 0.62), "r": r, "phi": np.full(3, 0.5), "circ_paper": 0.1,
                    "circ_exact": 0.1, "drop": 1000.0, "inner_radius": 0.04}

    def tearDown(self):
        wp.quantities, wp.cost, wp.failure_reason = self.saved

    def done(self, points, failed=()):
        """points: (study point, stub run) pairs; the run's folder on bed s is '<stub>-<s>'."""
        return [((name, ["--x", name], s), None if (name, s) in failed else f"{stub}-{s}")
                for name, stub in points for s in (1, 2, 3)]

    def test_the_errors_of_the_mean_and_the_speed_against_the_paper_mean(self):
        done = self.done([("paper", "paper"), ("soft-kn500", "fast")])
        rows = {r["point"]: r for r in wp.candidate_rows(done, [1, 2, 3], self.ref, FLOOR, "base")}
        self.assertAlmostEqual(rows["paper"]["cv"], 0.0)  # the mean of 0.60, 0.62, 0.64 is the reference's
        self.assertAlmostEqual(rows["soft-kn500"]["cv"], 0.08 / 0.62)
        self.assertAlmostEqual(rows["paper"]["cpu_s"], 92.0)
        self.assertAlmostEqual(rows["soft-kn500"]["speedup_vs_paper"], 92.0 / 32.0)
        self.assertAlmostEqual(rows["soft-kn500"]["cv_vs_floor"], (0.08 / 0.62) / 0.02)

    def test_a_failed_bed_gives_a_failed_row_naming_it(self):
        done = self.done([("paper", "paper"), ("steps50", "fast")], failed={("steps50", 2)})
        rows = {r["point"]: r for r in wp.candidate_rows(done, [1, 2, 3], self.ref, FLOOR, "base")}
        self.assertTrue(rows["steps50"]["failed"])
        self.assertIn("bed 2: 3529 of 3529 particles were lost", rows["steps50"]["reason"])
        self.assertFalse(rows["paper"]["failed"])

    def test_one_bed_no_candidates(self):
        done = [(("paper", ["--x"], 1), "paper-1")]
        self.assertEqual(wp.candidate_rows(done, [1], self.ref, FLOOR, "base"), [])

    def test_how_far_the_means_of_same_model_pairs_differ(self):
        # paper against skin1mm: means 0.62 and 0.70, so 0.08/0.70 apart in Cv and 0 in the rest;
        # soft-kn500 against soft-kn500-skin1mm: the same runs, 0 apart
        done = self.done([("paper", "paper"), ("skin1mm", "fast"), ("soft-kn500", "paper"), ("soft-kn500-skin1mm", "paper")])
        noise = wp.mean_noise(done, [1, 2, 3])
        self.assertEqual([p["points"] for p in noise["pairs"]], [["paper", "skin1mm"], ["soft-kn500", "soft-kn500-skin1mm"]])
        self.assertAlmostEqual(noise["pairs"][0]["differences"]["cv"], 0.08 / 0.70)
        self.assertAlmostEqual(noise["pairs"][1]["differences"]["cv"], 0.0)
        self.assertAlmostEqual(noise["rms"]["cv"], (0.08 / 0.70) / np.sqrt(2.0))
        self.assertAlmostEqual(noise["rms"]["circ_exact"], 0.0)

    def test_no_noise_from_an_incomplete_pair_or_one_bed(self):
        done = self.done([("paper", "paper"), ("skin1mm", "fast")], failed={("skin1mm", 3)})
        self.assertEqual(wp.mean_noise(done, [1, 2, 3]), {})
        self.assertEqual(wp.mean_noise([(("paper", ["--x"], 1), "paper-1"), (("skin1mm", ["--x"], 1), "fast-1")], [1]), {})

    def test_points_that_are_no_candidates_are_left_out(self):
        done = self.done([("radial8", "paper")])
        self.assertEqual(wp.candidate_rows(done, [1, 2, 3], self.ref, FLOOR, "base"), [])


class Table(unittest.TestCase):
    def test_failed_row_has_the_table_width_and_bold_below_the_floor(self):
        rows = [point("paper", 100, 0.10, 0.01), {"point": "broken", "options": "--y", "failed": True, "reason": "voidage <= 0"}]
        ref = {"circ_paper": 0.1, "circ_exact": 0.1, "drop": 1000.0, "inner_radius": 0.044, "cv": np.array([0.7])}
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "t.md")
            wp.write_table(rows, FLOOR, ref, path)
            lines = open(path).read().splitlines()
        widths = {line.count("|") for line in lines if line.startswith("|")}
        self.assertEqual(widths, {5 + len(wp.QUANTITIES)})
        self.assertIn("failed: voidage <= 0", lines[3])
        self.assertIn("**1.0**", lines[2])  # circ_exact 1 % < floor 2 %


if __name__ == "__main__":
    unittest.main()
