#!/usr/bin/python3
"""rfb-compare (the build's bin/rfb-compare, else python3 -m rfbcoating.compare) on synthetic
result sets: a set against itself differs by 0 everywhere and exits 0; against a copy with Cv
scaled by 1.1 it reports 10 % and fails a 5 % tolerance (exit 1); each bad input exits 2 with a
message naming the file and the column or key, and no traceback; a difference equal to its
tolerance up to round-off holds.

  test_compare.py [--compare PATH-TO-rfb-compare]"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import synthetic

COMMAND = [sys.executable, "-m", "rfbcoating.compare"]


def run(*args):
    p = subprocess.run(COMMAND + list(args), capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


class Held(unittest.TestCase):
    def test_a_difference_equal_to_the_tolerance_up_to_round_off_holds(self):
        from rfbcoating.compare import held
        # one 1.5 ms step of a 0.108 s median, as two different sums give it
        step_down, step_up = 1.0 - (0.1080000000000001 - 0.0015) / 0.1080000000000001, 0.0015 / 0.108
        self.assertNotEqual(step_down, step_up)
        self.assertTrue(held({"m": step_up}, "m", 0.0, step_down)[1])
        self.assertFalse(held({"m": step_up}, "m", 0.0, step_up * 1.001)[1])
        self.assertEqual(held({"m": "auto"}, "m", 0.25, 0.1), (0.25, True, "auto"))


class Compare(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.a = synthetic.result_set(os.path.join(cls.tmp.name, "a"))
        cls.scaled = synthetic.result_set(os.path.join(cls.tmp.name, "scaled"), cv_scale=1.1)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def copy(self, name):
        dest = os.path.join(self.tmp.name, name)
        shutil.rmtree(dest, ignore_errors=True)
        shutil.copytree(self.a, dest)
        return dest

    def metrics(self, out):
        with open(os.path.join(out, "metrics.json")) as f:
            return {m["name"]: m for m in json.load(f)["metrics"]}

    def test_set_against_itself_differs_by_zero_and_passes(self):
        out = os.path.join(self.tmp.name, "self")
        code, stdout, stderr = run(self.a, self.a, "--out", out)
        self.assertEqual(code, 0, stdout + stderr)
        metrics = self.metrics(out)
        self.assertEqual(len(metrics), 12)
        for name, m in metrics.items():
            self.assertEqual(m["verdict"], "PASS", name)
            self.assertEqual(m["difference"], 0.0, name)
        with open(os.path.join(out, "report.md")) as f:
            report = f.read()
        for png in ("cv.png", "cm_distribution.png", "circulation.png", "pressure_drop.png", "radial_profile.png"):
            self.assertIn(png, report)
            self.assertTrue(os.path.getsize(os.path.join(out, png)) > 0, png)

    def test_cv_scaled_by_1_1_reports_10_percent_and_fails_5_percent(self):
        out = os.path.join(self.tmp.name, "scaled-report")
        tol = os.path.join(self.tmp.name, "tol5.json")
        with open(tol, "w") as f:
            json.dump({"cv_max_rel": 0.05, "cv_rms_rel": 0.05}, f)
        code, stdout, stderr = run(self.a, self.scaled, "--tolerances", tol, "--out", out, "--no-plots")
        self.assertEqual(code, 1, stdout + stderr)
        metrics = self.metrics(out)
        for name in ("cv_max_rel", "cv_rms_rel"):
            self.assertAlmostEqual(metrics[name]["difference"], 0.10, places=12, msg=name)
            self.assertEqual(metrics[name]["verdict"], "FAIL", name)
        self.assertEqual(metrics["cm_ks"]["verdict"], "PASS")  # only Cv was scaled
        self.assertIn("FAIL", stdout)

    def bad(self, b, *words, extra=()):
        code, stdout, stderr = run(self.a, b, "--out", os.path.join(self.tmp.name, "bad"), "--no-plots", *extra)
        self.assertEqual(code, 2, stdout + stderr)
        self.assertNotIn("Traceback", stderr)
        for w in words:
            self.assertIn(w, stderr)

    def edit(self, folder, name, old, new):
        path = os.path.join(folder, name)
        with open(path) as f:
            text = f.read()
        with open(path, "w") as f:
            f.write(text.replace(old, new, 1))

    def test_missing_column_exits_2(self):
        b = self.copy("nocolumn")
        self.edit(b, "circulation.csv", "id,interval", "id,duration")
        self.bad(b, os.path.join(b, "circulation.csv"), "'interval'")

    def test_bad_header_exits_2(self):
        b = self.copy("badheader")
        self.edit(b, "coating.csv", "time,cv,mean_cm,never_coated", "time,cv,cv,never_coated")
        self.bad(b, os.path.join(b, "coating.csv"), "bad header")

    def test_no_time_overlap_exits_2(self):
        b = synthetic.result_set(os.path.join(self.tmp.name, "later"), time_shift=10.0)
        with open(os.path.join(b, "manifest.json")) as f:
            m = json.load(f)
        m["coating_start"] = -100.0  # coating time of B far from A's
        with open(os.path.join(b, "manifest.json"), "w") as f:
            json.dump(m, f)
        self.bad(b, "coating.csv", "no overlap", "'time'")

    def test_missing_folder_exits_2(self):
        self.bad(os.path.join(self.tmp.name, "nowhere"), "nowhere", "no such results folder")

    def test_bad_tolerances_file_exits_2(self):
        tol = os.path.join(self.tmp.name, "bad-tol.json")
        with open(tol, "w") as f:
            json.dump({"cv_maximum": 0.05}, f)
        self.bad(self.a, "bad-tol.json", "unknown key 'cv_maximum'", "cv_max_rel", extra=("--tolerances", tol))
        with open(tol, "w") as f:
            json.dump({"cv_max_rel": "five"}, f)
        self.bad(self.a, "bad-tol.json", "'cv_max_rel'", "'five'", extra=("--tolerances", tol))


if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("--compare", help="the rfb-compare to test (default: python3 -m rfbcoating.compare)")
    a, rest = p.parse_known_args()
    if a.compare:
        COMMAND = [a.compare]
    unittest.main(argv=[sys.argv[0]] + rest)
