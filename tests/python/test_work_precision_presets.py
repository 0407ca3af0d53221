#!/usr/bin/python3
"""validation/work_precision.py's choice of the presets and its table, on hand-made study rows:
fast is the cheapest point of the numerics within two noise floors of the reference; when none
is, the cheapest point cheaper than the paper's whose Cv and exact circulation time are at most
one floor further from the reference than the paper point's; model choices never; a failed point
gets a row of the table's width."""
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

    def test_no_floor_no_fast(self):
        p = wp.presets([point("paper", 100, 0.1, 0.01)], {}, 100.0, [400.0])
        self.assertIsNone(p["fast"])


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
