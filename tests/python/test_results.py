#!/usr/bin/python3
"""rfbcoating.results: a written folder reads back the same numbers; every bad input raises
ResultsError naming the file and the column or key."""
import json
import os
import tempfile
import unittest

import numpy as np

from rfbcoating import results
from rfbcoating.results import ResultsError

import synthetic


def load(path):
    with open(path) as f:
        return f.read()


def save(path, text):
    with open(path, "w") as f:
        f.write(text)


class RoundTrip(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.folder = os.path.join(self.tmp.name, "run", "results")

    def tearDown(self):
        self.tmp.cleanup()

    def test_written_folder_reads_back_every_value_bit_for_bit(self):
        rows = [(0.1, 0.3333333333333333, 2.5e-7, 0.25), (0.2, 1e-300, 3.0, 0.0)]
        results.write(self.folder, synthetic.MANIFEST, coating=rows, particles_cm=[(0.1, 7, 1.5)],
                      circulation=[(7, 0.125)], pressure_drop={"time": [0.0, 0.1], "dp": [10.0, 11.5]})
        r = results.read(self.folder)
        self.assertEqual(r.manifest["format"], results.FORMAT)
        self.assertEqual(r.manifest["case"], "test")
        np.testing.assert_array_equal(r.coating["cv"], [0.3333333333333333, 1e-300])
        np.testing.assert_array_equal(r.coating["mean_cm"], [2.5e-7, 3.0])
        self.assertEqual(r.particles_cm["id"].dtype.kind, "i")
        np.testing.assert_array_equal(r.pressure_drop["dp"], [10.0, 11.5])
        self.assertIsNone(r.radial_profile)
        self.assertIsNone(r.bed_height)

    def test_a_solver_without_pressure_drop_writes_a_valid_folder(self):
        results.write(self.folder, synthetic.MANIFEST, coating=[(0, 0, 0, 1)], particles_cm=[], circulation=[])
        r = results.read(self.folder)
        self.assertIsNone(r.pressure_drop)
        self.assertEqual(len(r.circulation["interval"]), 0)

    def test_rewrite_removes_optional_files_it_no_longer_has(self):
        synthetic.result_set(self.folder)
        self.assertTrue(os.path.exists(os.path.join(self.folder, "pressure_drop.csv")))
        synthetic.result_set(self.folder, pressure=False)
        self.assertIsNone(results.read(self.folder).pressure_drop)
        self.assertEqual([f for f in os.listdir(self.folder) if ".tmp" in f], [])

    def test_missing_required_table_refused_at_write(self):
        with self.assertRaisesRegex(ResultsError, r"circulation\.csv: required"):
            results.write(self.folder, synthetic.MANIFEST, coating=[], particles_cm=[])

    def test_missing_manifest_key_refused_at_write(self):
        with self.assertRaisesRegex(ResultsError, r"manifest\.json.*'coating_start'"):
            results.write(self.folder, {k: v for k, v in synthetic.MANIFEST.items() if k != "coating_start"},
                          coating=[], particles_cm=[], circulation=[])

    def test_non_numeric_value_refused_at_write(self):
        with self.assertRaisesRegex(ResultsError, r"coating\.csv: row 1, column cv: 'x'"):
            results.write(self.folder, synthetic.MANIFEST, coating=[(0, "x", 0, 1)], particles_cm=[], circulation=[])


class BadInput(unittest.TestCase):
    """Each corruption of a good folder, and the words the error must hold."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.folder = synthetic.result_set(os.path.join(self.tmp.name, "results"))

    def tearDown(self):
        self.tmp.cleanup()

    def edit(self, name, old, new):
        path = os.path.join(self.folder, name)
        text = load(path)
        self.assertIn(old, text)
        save(path, text.replace(old, new, 1))

    def refused(self, *words):
        with self.assertRaises(ResultsError) as caught:
            results.read(self.folder)
        for w in words:
            self.assertIn(w, str(caught.exception))

    def test_missing_column(self):
        self.edit("coating.csv", "time,cv,mean_cm,never_coated", "time,Cv,mean_cm,never_coated")
        self.refused("coating.csv", "no column 'cv'")

    def test_repeated_column_is_a_bad_header(self):
        self.edit("pressure_drop.csv", "time,dp", "time,time")
        self.refused("pressure_drop.csv", "bad header")

    def test_empty_file_has_no_header(self):
        open(os.path.join(self.folder, "circulation.csv"), "w").close()
        self.refused("circulation.csv", "no header", "id,interval")

    def test_non_numeric_value(self):
        self.edit("particles_cm.csv", "\n0.0,1,0.0\n", "\n0.0,1,abc\n")
        self.refused("particles_cm.csv", "column 'cm'", "'abc'")

    def test_non_integer_id(self):
        self.edit("particles_cm.csv", "\n0.0,1,0.0\n", "\n0.0,1.5,0.0\n")
        self.refused("particles_cm.csv", "column 'id'", "'1.5'")

    def test_infinite_value(self):
        self.edit("pressure_drop.csv", "\n0.0,", "\n0.0,inf,")
        self.refused("pressure_drop.csv")

    def test_ragged_row(self):
        self.edit("bed_height.csv", "\n0.0,", "\n0.0,1,")
        self.refused("bed_height.csv", "line 2")

    def test_time_running_backwards(self):
        self.edit("coating.csv", "\n0.0,", "\n9.0,")
        self.refused("coating.csv", "column 'time'", "backwards")

    def test_unknown_format(self):
        m = json.loads(load(os.path.join(self.folder, "manifest.json")))
        m["format"] = "rfb-results/2"
        save(os.path.join(self.folder, "manifest.json"), json.dumps(m))
        self.refused("manifest.json", "'format'", "unknown format")

    def test_manifest_key_missing(self):
        m = json.loads(load(os.path.join(self.folder, "manifest.json")))
        del m["particles"]
        save(os.path.join(self.folder, "manifest.json"), json.dumps(m))
        self.refused("manifest.json", "'particles'")

    def test_manifest_not_json(self):
        save(os.path.join(self.folder, "manifest.json"), "{")
        self.refused("manifest.json", "not JSON")

    def test_required_file_missing(self):
        os.remove(os.path.join(self.folder, "circulation.csv"))
        self.refused("circulation.csv", "missing")

    def test_missing_folder(self):
        with self.assertRaisesRegex(ResultsError, "no-such-folder: no such results folder"):
            results.read(os.path.join(self.tmp.name, "no-such-folder"))


class SaveFigure(unittest.TestCase):
    """results.save_figure: a PNG written whole, or the last complete one left in place."""

    def test_a_figure_is_written_as_a_png(self):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        with tempfile.TemporaryDirectory() as tmp:
            fig, ax = plt.subplots()
            ax.plot([0, 1], [1, 0])
            results.save_figure(fig, os.path.join(tmp, "a.png"), dpi=50)
            plt.close(fig)
            with open(os.path.join(tmp, "a.png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            self.assertEqual(os.listdir(tmp), ["a.png"])

    def test_a_figure_that_fails_half_way_leaves_the_old_one_and_no_temporary(self):
        class Failing:
            def savefig(self, path, **options):
                with open(path, "wb") as f:
                    f.write(b"\x89PNG half")
                raise RuntimeError("stopped")
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "a.png")
            with open(path, "wb") as f:
                f.write(b"the last complete figure")
            with self.assertRaises(RuntimeError):
                results.save_figure(Failing(), path)
            with open(path, "rb") as f:
                self.assertEqual(f.read(), b"the last complete figure")
            self.assertEqual(os.listdir(tmp), ["a.png"])

    def test_a_path_without_an_extension_is_refused_before_anything_is_written(self):
        class Unused:
            def savefig(self, path, **options):
                raise AssertionError("savefig called")
        with tempfile.TemporaryDirectory() as tmp:
            with self.assertRaisesRegex(ValueError, "no extension"):
                results.save_figure(Unused(), os.path.join(tmp, "figure"))
            self.assertEqual(os.listdir(tmp), [])


if __name__ == "__main__":
    unittest.main()
