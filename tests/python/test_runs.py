#!/usr/bin/python3
"""rfbcoating.runs.read_coupled_case and rfbcoating.openfoam.coupling_value on a
couplingProperties of the coupled drivers' shape: numbers by name (vector entries of the same
name passed over), the defaults of the optional ones, the missing required ones named."""
import os
import tempfile
import unittest

from rfbcoating.openfoam import coupling_value
from rfbcoating import runs
from rfbcoating.runs import read_coupled_case

PROPERTIES = """FoamFile { version 2.0; format ascii; class dictionary; object couplingProperties; }
frame           { omega (0 40.4 0); origin (0 0 0); }
distributor
{
    superficialVelocity 4.3388;   // m/s
    vesselOmega         (0 40.4 0); // rad/s, for swirl vessel in either frame
}
liggghtsCoeffs
{
    demTimeStep         1.5e-05;   // s
    variables
    {
        depth           0.006;
        filterRadius    0.02;   // m
        vesselOmega     40.4;    // rad/s
        coatStart       0.3;
%s    }
}
"""


def run_folder(tmp, extra=""):
    os.makedirs(os.path.join(tmp, "constant"), exist_ok=True)
    with open(os.path.join(tmp, "constant", "couplingProperties"), "w") as f:
        f.write(PROPERTIES % extra)
    return tmp


class CoupledCase(unittest.TestCase):
    def test_numbers_and_defaults(self):
        with tempfile.TemporaryDirectory() as tmp:
            case = read_coupled_case(run_folder(tmp))
        self.assertEqual(case, {"superficialVelocity": 4.3388, "vesselOmega": 40.4, "depth": 0.006,
                                "filterRadius": 0.02, "demTimeStep": 1.5e-05, "coatStart": 0.3,
                                "sprayOn": 0.0, "clockOrigin": 0.0})

    def test_the_last_entry_of_a_name_counts(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = run_folder(tmp, "        depth           0.012;\n")
            self.assertEqual(read_coupled_case(run)["depth"], 0.012)
            self.assertEqual(coupling_value(run, "depth"), 0.006)  # the first
            self.assertIsNone(coupling_value(run, "sprayOn"))

    def test_a_missing_number_is_named(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = run_folder(tmp)
            path = os.path.join(run, "constant", "couplingProperties")
            with open(path) as f:
                text = f.read().replace("filterRadius", "filterRadiusX").replace("demTimeStep", "dt")
            with open(path, "w") as f:
                f.write(text)
            with self.assertRaises(SystemExit) as stop:
                read_coupled_case(run)
        self.assertIn("no filterRadius, demTimeStep", str(stop.exception))




class DemClock(unittest.TestCase):
    """rfbcoating.runs.dem_clock: LIGGGHTS' clock from the first row of postProcessing/coating.csv,
    not step x dt, which is wrong for a coupled run at another DEM step than its spun-up bed's."""

    def test_anchored_on_the_fix_output_when_the_step_changed(self):
        # the fast preset's run: a bed spun up to 2.0 s at 1.5e-5 s (step 133333), then 4.74e-5 s
        with tempfile.TemporaryDirectory() as tmp:
            os.makedirs(os.path.join(tmp, "postProcessing"))
            with open(os.path.join(tmp, "postProcessing", "coating.csv"), "w") as f:
                f.write("step,time,meanCoating,stdCoating,Cv,uncoatedFraction\n"
                        "133380,2.0022278,0,0,0,1\n133440,2.0050718,0,0,0,1\n")
            clock = runs.dem_clock(tmp, 4.74e-5)
            self.assertAlmostEqual(clock(133333), 2.0, delta=1e-9)  # the coupled run's first dump
            self.assertAlmostEqual(clock(133333 + 10000), 2.474, delta=1e-9)
            self.assertGreater(abs(133333 * 4.74e-5 - 2.0), 4.3)  # what step x dt had made of it

    def test_without_the_fix_output_the_first_dump_is_the_clock_origin(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = run_folder(tmp, "        clockOrigin     2.0;\n")
            os.makedirs(os.path.join(run, "VTK-particles"))
            for step in (134000, 133333):
                open(os.path.join(run, "VTK-particles", f"particles_{step}.txt"), "w").close()
            open(os.path.join(run, "VTK-particles", "particles_final.txt"), "w").close()
            clock = runs.dem_clock(run, 4.74e-5)
            self.assertEqual(clock(133333), 2.0)
            self.assertAlmostEqual(clock(134000), 2.0 + 667 * 4.74e-5, delta=1e-12)

    def test_without_fix_output_or_dumps_step_times_dt(self):
        with tempfile.TemporaryDirectory() as tmp:
            self.assertEqual(runs.dem_clock(tmp, 1.5e-5)(2000), 2000 * 1.5e-5)


class ShortRun(unittest.TestCase):
    """rfbcoating.circulation.tracked_rows (write_results.py's particles_cm and circulation tables)
    on a run shorter than two samples of the tracked particles: its one sample kept, no
    circulation interval (it used to stop the driver with exit 2)."""

    def test_one_snapshot_gives_samples_and_no_interval(self):
        from rfbcoating.circulation import tracked_rows
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "tracked.txt")
            with open(path, "w") as f:
                f.write("ITEM: TIMESTEP\n133333\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
                        "ITEM: ATOMS id f_spray[1]\n7 0\n3 0\n")
            rows, intervals = tracked_rows(path, lambda step: (step - 133333) * 4.74e-5)
            self.assertEqual(rows, [(0.0, 3, 0.0), (0.0, 7, 0.0)])
            self.assertEqual(intervals, [])
            open(path, "w").close()
            self.assertEqual(tracked_rows(path, lambda step: 0.0), ([], []))


class BuildBin(unittest.TestCase):
    """rfbcoating.runs.build_bin: $RFB_BIN first, else the folder of .rfb-build-dir, else an exit."""

    def setUp(self):
        self.saved = (os.environ.pop("RFB_BIN", None), runs.REPOSITORY)
        self.tmp = tempfile.TemporaryDirectory()
        runs.REPOSITORY = self.tmp.name

    def tearDown(self):
        if self.saved[0] is not None:
            os.environ["RFB_BIN"] = self.saved[0]
        runs.REPOSITORY = self.saved[1]
        self.tmp.cleanup()

    def test_rfb_bin_wins(self):
        os.environ["RFB_BIN"] = "/some/build/bin"
        self.assertEqual(runs.build_bin(), "/some/build/bin")
        del os.environ["RFB_BIN"]

    def test_marker_of_the_last_setup(self):
        with open(os.path.join(self.tmp.name, ".rfb-build-dir"), "w") as f:
            f.write("/elsewhere/b2\n")
        self.assertEqual(runs.build_bin(), "/elsewhere/b2/bin")

    def test_no_build_exits_with_the_remedy(self):
        with self.assertRaises(SystemExit) as e:
            runs.build_bin()
        self.assertIn("scripts/setup.sh", str(e.exception.code))


FB_PROPERTIES = """FoamFile { version 2.0; format ascii; class dictionary; object couplingProperties; }
liggghtsCoeffs
{
    demTimeStep         1.5e-05;   // s
}
"""


def tracked_dump(path, cms_by_step):
    """A LIGGGHTS text dump of two particles' C_m, one snapshot per (step, (cm1, cm2))."""
    with open(path, "w") as f:
        for step, cms in cms_by_step:
            f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
                    "ITEM: ATOMS id f_spray[1]\n")
            for k, cm in enumerate(cms):
                f.write(f"{k + 1} {cm}\n")


class CirculationTimes(unittest.TestCase):
    def test_a_bed_that_does_not_turn(self):
        # The FB's couplingProperties has no vesselOmega and no filterRadius: the circulation
        # times are read all the same, without a period (fig13 read the FB through the RFB's
        # required numbers and stopped).
        with tempfile.TemporaryDirectory() as run:
            os.makedirs(os.path.join(run, "constant"))
            os.makedirs(os.path.join(run, "postProcessing"))
            os.makedirs(os.path.join(run, "VTK-particles"))
            with open(os.path.join(run, "constant", "couplingProperties"), "w") as f:
                f.write(FB_PROPERTIES)
            with open(os.path.join(run, "postProcessing", "coating.csv"), "w") as f:
                f.write("step,time,meanCirculationTime\n100,0.0015,0.25\n200,0.003,0.5\n")
            # particle 1 in the zone at steps 100-200, out, back at 600: one interval
            steps = [(100 * k, (min(k, 2) + max(k - 5, 0), 0)) for k in range(0, 8)]
            tracked_dump(os.path.join(run, "VTK-particles", "tracked.txt"), steps)
            exact, paper = runs.circulation_times(run)
        self.assertEqual(exact, 0.5)
        self.assertNotIn("period_s", paper)
        self.assertEqual(paper["particles"], 2)



class RunVersion(unittest.TestCase):
    def test_divided_runs_carry_the_divided_voidage_version_and_centre_runs_do_not(self):
        self.assertEqual(runs.run_version(["--umf", "annulus", "--voidage", "centre"]), runs.RUN_VERSION)
        self.assertEqual(runs.run_version(["--end", "1.8"]), runs.RUN_VERSION)
        divided = runs.run_version(["--voidage", "divided", "--voidage-smoothing", "0.002"])
        self.assertEqual(divided, runs.RUN_VERSION + "+" + runs.DIVIDED_VOIDAGE_VERSION)
        # a value "divided" of another option is not the voidage
        self.assertEqual(runs.run_version(["--run-dir", "divided"]), runs.RUN_VERSION)


class UmfCache(unittest.TestCase):
    """The drivers' check of a cached u_mf (run_rfb_coupled.sh calls umf_cache_is_current)."""

    def entry(self, tmp, text):
        path = os.path.join(tmp, "umf_ramp.json")
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_only_a_finite_mean_of_this_solver_version_is_used(self):
        with tempfile.TemporaryDirectory() as tmp:
            centre = '{"umf_ramp": 2.2641, "run_version": "%s"}' % runs.run_version([])
            self.assertTrue(runs.umf_cache_is_current(self.entry(tmp, centre), "centre"))
            # the divided voidage carries its own version: a centre stamp is not its
            self.assertFalse(runs.umf_cache_is_current(self.entry(tmp, centre), "divided"))
            divided = '{"umf_ramp": 2.1, "run_version": "%s"}' % runs.run_version(["--voidage", "divided"])
            self.assertTrue(runs.umf_cache_is_current(self.entry(tmp, divided), "divided"))
            for text in ('{"umf_ramp": 2.3379}',  # made before the caches were stamped
                         '{"umf_ramp": 2.3379, "run_version": "issue7-4"}',
                         '{"umf_ramp": NaN, "run_version": "%s"}' % runs.RUN_VERSION,
                         '{"umf_ramp": null, "run_version": "%s"}' % runs.RUN_VERSION,
                         '{"run_version": "%s"}' % runs.RUN_VERSION,
                         '{"umf_ramp": "2.26", "run_version": "%s"}' % runs.RUN_VERSION,  # not a number
                         '{"umf_ramp": true, "run_version": "%s"}' % runs.RUN_VERSION,
                         '{"umf_ramp": 2.26, "run_version": "%s"' % runs.RUN_VERSION,  # cut short
                         '[2.26]'):
                self.assertFalse(runs.umf_cache_is_current(self.entry(tmp, text), "centre"), text)
            self.assertFalse(runs.umf_cache_is_current(os.path.join(tmp, "missing.json"), "centre"))

if __name__ == "__main__":
    unittest.main()
