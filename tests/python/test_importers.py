#!/usr/bin/python3
"""rfb-import (rfbcoating.importers): a LIGGGHTS dump series and a plain CSV with other column
names give the same rfb-results/1 folder as the C_m samples they hold; a missing source column
exits 2 naming the file and the column."""
import os
import tempfile
import unittest

import numpy as np

from rfbcoating import importers, results

CMS = np.array([[0, 0, 0], [1, 0, 2], [1, 1, 3]], dtype=float)  # samples x particles (ids 3, 5, 9)
IDS = [3, 5, 9]


class Import(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def check(self, folder, times):
        r = results.read(folder)
        np.testing.assert_allclose(r.coating["time"], times)
        np.testing.assert_allclose(r.coating["mean_cm"], CMS.mean(axis=1))
        np.testing.assert_allclose(r.coating["never_coated"], [1.0, 1 / 3, 0.0])
        self.assertEqual(sorted(set(r.particles_cm["id"])), IDS)
        self.assertEqual(r.manifest["particles"], 3)

    def test_dump_series(self):
        for k, step in enumerate((100, 200, 300)):
            with open(os.path.join(self.dir, "dump_%d.txt" % step), "w") as f:
                f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
                        "ITEM: ATOMS id x f_spray[1]\n" % step)
                for j in (2, 0, 1):  # any order
                    f.write("%d 0.5 %g\n" % (IDS[j], CMS[k, j]))
        out = os.path.join(self.dir, "from-dumps")
        self.assertEqual(importers.main(["dumps", os.path.join(self.dir, "dump_*.txt"), "--dt", "1e-3", "--out", out]), 0)
        self.check(out, [0.1, 0.2, 0.3])

    def test_csv_with_a_column_mapping(self):
        src = os.path.join(self.dir, "samples.csv")
        with open(src, "w") as f:
            f.write("t,pid,mass,other\n")
            for k, t in enumerate((0.5, 0.6, 0.7)):
                for j, i in enumerate(IDS):
                    f.write("%g,%d,%g,x\n" % (t, i, CMS[k, j]))
        dp = os.path.join(self.dir, "dp.csv")
        with open(dp, "w") as f:
            f.write("t,deltaP\n0.5,100\n0.6,101\n")
        out = os.path.join(self.dir, "from-csv")
        code = importers.main(["csv", "--table", "particles_cm", src, "time=t,id=pid,cm=mass",
                               "--table", "pressure_drop", dp, "time=t,dp=deltaP", "--out", out, "--coating-start", "0.5"])
        self.assertEqual(code, 0)
        self.check(out, [0.5, 0.6, 0.7])
        np.testing.assert_array_equal(results.read(out).pressure_drop["dp"], [100, 101])

    def test_missing_source_column_exits_2(self):
        src = os.path.join(self.dir, "samples.csv")
        with open(src, "w") as f:
            f.write("t,pid,mass\n0.5,3,0\n")
        out = os.path.join(self.dir, "bad")
        self.assertEqual(importers.main(["csv", "--table", "particles_cm", src, "time=t,id=pid,cm=coating", "--out", out]), 2)
        self.assertFalse(os.path.exists(os.path.join(out, "manifest.json")))


if __name__ == "__main__":
    unittest.main()
