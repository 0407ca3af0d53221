#!/usr/bin/python3
"""cases/fb-paper/plot_fb.py's cost of a run made in pieces (continued from checkpoints): each
piece's wall clock starts at 0 and its log is kept as log.cfdDemFoam.until-<T>, so the run's
cfdDemFoam time is the sum of the pieces' last progress lines and the DEM / CFD / coupling shares
are weighted by the pieces' wall times; hand values, on hand-made logs."""
import importlib.util
import os
import tempfile
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
spec = importlib.util.spec_from_file_location("plot_fb", os.path.join(ROOT, "cases", "fb-paper", "plot_fb.py"))
plot_fb = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot_fb)


def progress(t, wall, dem, cfd, cpl):
    return (f"progress: t = {t} s (50 %), wall {wall} s, ETA 10 s; DEM {dem} %, CFD {cfd} %, coupling {cpl} %; "
            "voidage 0.3 to 1, particles 30000 (outside mesh 0)\n")


class SolverCost(unittest.TestCase):
    def write(self, folder, name, lines):
        with open(os.path.join(folder, name), "w") as f:
            f.write("Time = 0.1\n" + "".join(lines))

    def test_one_piece_is_its_last_progress_line(self):
        with tempfile.TemporaryDirectory() as run:
            self.write(run, "log.cfdDemFoam", [progress(0.1, 5.0, 50, 40, 10), progress(0.2, 12.5, 60, 30, 10)])
            self.assertEqual(plot_fb.solver_cost(run), (12.5, 60.0, 30.0, 10.0, 1))

    def test_pieces_are_summed_and_their_shares_weighted_by_wall_time(self):
        with tempfile.TemporaryDirectory() as run:
            # pieces of 300 s, 100 s and 600 s, in the order of their ends (until-10 sorts before until-8.1 as text)
            self.write(run, "log.cfdDemFoam.until-8.1", [progress(8.12, 100.0, 40, 50, 10)])
            self.write(run, "log.cfdDemFoam.until-10", [progress(10.0, 600.0, 45, 45, 10)])
            self.write(run, "log.cfdDemFoam.until-2.5", [progress(1.0, 50.0, 1, 1, 1), progress(2.51, 300.0, 50, 40, 10)])
            self.write(run, "log.cfdDemFoam", [progress(10.8, 200.0, 35, 55, 10)])
            self.write(run, "log.cfdDemFoam.until-8.1.orig", [progress(8.12, 999.0, 1, 1, 1)])  # not a piece
            wall, dem, cfd, cpl, n = plot_fb.solver_cost(run)
            self.assertEqual((wall, n), (1200.0, 4))
            self.assertAlmostEqual(dem, (300 * 50 + 100 * 40 + 600 * 45 + 200 * 35) / 1200.0, places=12)
            self.assertAlmostEqual(cfd, (300 * 40 + 100 * 50 + 600 * 45 + 200 * 55) / 1200.0, places=12)
            self.assertAlmostEqual(cpl, 10.0, places=12)

    def test_no_progress_line_gives_none(self):
        with tempfile.TemporaryDirectory() as run:
            self.assertIsNone(plot_fb.solver_cost(run))
            self.write(run, "log.cfdDemFoam", ["FOAM FATAL ERROR\n"])
            self.assertIsNone(plot_fb.solver_cost(run))


if __name__ == "__main__":
    unittest.main()
