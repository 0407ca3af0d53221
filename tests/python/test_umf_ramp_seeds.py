#!/usr/bin/python3
"""validation/rfb_umf_ramp.py's u_mf over several beds, on hand-made ramps: the mean, the sample
standard deviation and the standard error it writes into umf_ramp.json (the drivers' --umf ramp
reads `umf_ramp`), a complete ramp reused only when every option it was made with matches, and
the bad --seeds/--restart combinations refused with the option's name."""
import argparse
import importlib.util
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest
from unittest import mock

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "validation", "rfb_umf_ramp.py")
SPEC = importlib.util.spec_from_file_location("rfb_umf_ramp", SCRIPT)
ramp = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(ramp)


def options(**changes):
    a = argparse.Namespace(G=10.0, multiple=1.5, ramp=1.0, filter=0.02, voidage="centre", voidage_smoothing=0.0,
                           swirl="slip", model="A", fluid_velocity="cell", inviscid=False, steps=10,
                           filter_wall="lab", np=1, check=False, tolerance=0.05)
    for k, v in changes.items():
        setattr(a, k, v)
    return a


def one_ramp(a, umf, packed, restart=None):
    r = ramp.ramp_options(a, restart)
    r.update({"umf_ramp": umf, "umf_wenyu": 2.7775, "umf_annulus": packed, "umf_surface": 1.88,
              "packed_branch_over_ergun": 1.0, "plateau_pa": 940.0, "weight_pa": 880.0,
              "plateau_over_weight": 940.0 / 880.0, "bed_inner_radius": 0.0479, "bed_voidage": 0.40,
              "ramp_end_u0": 4.17, "curve": ([0.0, 1.0, 2.0, 3.0], [0.0, 300.0, 700.0, 940.0])})
    return r


class Seeds(unittest.TestCase):
    def test_mean_spread_and_standard_error_by_hand(self):
        a = options()
        results = [one_ramp(a, 2.2, 2.20), one_ramp(a, 2.4, 2.30), one_ramp(a, 2.3, 2.25)]
        with tempfile.TemporaryDirectory() as run:
            ramp.combine(run, a, results)
            out = json.load(open(os.path.join(run, "umf_ramp.json")))
            # mean 2.3; deviations -0.1, 0.1, 0: sample variance 0.02 / 2 = 0.01
            self.assertAlmostEqual(out["umf_ramp"], 2.3, places=12)
            self.assertAlmostEqual(out["umf_ramp_std"], 0.1, places=12)
            self.assertAlmostEqual(out["umf_ramp_sem"], 0.1 / math.sqrt(3), places=12)
            self.assertEqual(out["umf_ramp_seeds"], [2.2, 2.4, 2.3])
            self.assertEqual(out["seeds"], 3)
            self.assertAlmostEqual(out["umf_annulus"], 2.25, places=12)
            self.assertNotIn("curve", out)
            text = open(os.path.join(run, "umf_ramp.txt")).read()
            self.assertIn("2.3000 m/s, the mean over the beds of seeds 1-3", text)
            self.assertTrue(os.path.exists(os.path.join(run, "umf_ramp.png")))
            self.assertEqual(sorted(f for f in os.listdir(run) if ".tmp" in f), [])

    def test_check_holds_the_mean_to_the_packed_annulus(self):
        a = options(check=True, tolerance=0.05)
        with tempfile.TemporaryDirectory() as run:
            ramp.combine(run, a, [one_ramp(a, 2.2, 2.2), one_ramp(a, 2.3, 2.2)])  # mean 2.25: +2.3 %
            with self.assertRaises(SystemExit) as stop:
                ramp.combine(run, a, [one_ramp(a, 2.4, 2.2), one_ramp(a, 2.5, 2.2)])  # mean 2.45: +11 %
            self.assertIn("+11.4 % off the packed annulus", str(stop.exception.code))

    def test_a_complete_ramp_is_reused_only_with_the_same_options(self):
        a = options()
        with tempfile.TemporaryDirectory() as run:
            self.assertFalse(ramp.same_ramp(run, a, None))  # nothing there
            with open(os.path.join(run, "umf_ramp.json"), "w") as f:
                json.dump({k: v for k, v in one_ramp(a, 2.3, 2.2, "/beds/seed2.restart").items() if k != "curve"}, f)
            self.assertTrue(ramp.same_ramp(run, a, "/beds/seed2.restart"))
            self.assertFalse(ramp.same_ramp(run, a, "/beds/seed3.restart"))  # another bed
            self.assertFalse(ramp.same_ramp(run, options(filter_wall="lab-mesh"), "/beds/seed2.restart"))
            self.assertFalse(ramp.same_ramp(run, options(G=20.0), "/beds/seed2.restart"))
            self.assertFalse(ramp.same_ramp(run, options(np=2), "/beds/seed2.restart"))
            # a ramp of another solver version, or one that gave no u_mf, is made again
            for changes in ({"run_version": "issue7-0"}, {"umf_ramp": float("nan")}):
                with open(os.path.join(run, "umf_ramp.json"), "w") as f:
                    d = {k: v for k, v in one_ramp(a, 2.3, 2.2, "/beds/seed2.restart").items() if k != "curve"}
                    d.update(changes)
                    json.dump(d, f)
                self.assertFalse(ramp.same_ramp(run, a, "/beds/seed2.restart"), changes)

    def test_a_ramp_without_u_mf_writes_no_mean(self):
        a = options()
        with tempfile.TemporaryDirectory() as run:
            with self.assertRaises(SystemExit) as stop:
                ramp.combine(run, a, [one_ramp(a, 2.2, 2.2), one_ramp(a, float("nan"), 2.2)])
            self.assertIn("the ramp of the bed of seed 2 gave no u_mf", str(stop.exception.code))
            self.assertFalse(os.path.exists(os.path.join(run, "umf_ramp.json")))


class Resume(unittest.TestCase):
    """main()'s choice of which beds to ramp, with the coupled run, the analysis and the spin-ups
    stubbed: a measurement whose mean is missing keeps its complete ramps; one whose mean is there
    ramps every bed again; a ramp about to run leaves no result of an earlier ramp behind."""

    def measure(self, run, complete, stop_at=None):
        """Run main() --seeds 3 into `run` with seeds `complete` already ramped with these options;
        returns the seeds ramped again and whether another seed's old result was there when each
        ran. stop_at: the run of that seed is killed (the measurement stops there)."""
        ran, stale = [], []
        restarts = {1: None, 2: "/beds/seed2.restart", 3: "/beds/seed3.restart"}
        for seed in complete:
            os.makedirs(os.path.join(run, f"seed{seed}"), exist_ok=True)
            with open(os.path.join(run, f"seed{seed}", "umf_ramp.json"), "w") as f:
                json.dump({k: v for k, v in one_ramp(options(), 2.3, 2.2, restarts[seed]).items() if k != "curve"}, f)

        def coupled_run(command):
            folder = command[command.index("--run-dir") + 1]
            ran.append(int(folder[-1]))
            # any bed's result still there from an earlier measurement (the ones ramped in this
            # measurement so far are this one's)
            stale.append(any(os.path.exists(os.path.join(run, f"seed{k}", "umf_ramp.json"))
                             for k in range(int(folder[-1]), 4)))
            if int(folder[-1]) == stop_at:
                raise KeyboardInterrupt  # killed
            return subprocess.CompletedProcess(command, 0)

        def analyse(folder, a, restart=None):  # writes its result beside the ramp, as the real one does
            result = one_ramp(a, 2.2 + 0.1 * int(folder[-1]), 2.2, restart)
            os.makedirs(folder, exist_ok=True)
            with open(os.path.join(folder, "umf_ramp.json"), "w") as f:
                json.dump({k: v for k, v in result.items() if k != "curve"}, f)
            return result

        argv = ["rfb_umf_ramp.py", "--G", "10", "--multiple", "1.5", "--ramp", "1.0", "--seeds", "3", "--run-dir", run]
        with mock.patch.object(ramp.subprocess, "run", coupled_run), mock.patch.object(ramp, "analyse", analyse), \
                mock.patch.object(ramp, "spun_up_bed", lambda seed, G: restarts[seed]), mock.patch.object(sys, "argv", argv):
            try:
                ramp.main()
            except KeyboardInterrupt:
                return ran, stale
        self.assertAlmostEqual(json.load(open(os.path.join(run, "umf_ramp.json")))["umf_ramp"], 2.4, places=12)
        return ran, stale

    def test_an_interrupted_measurement_keeps_its_complete_ramps(self):
        with tempfile.TemporaryDirectory() as run:
            self.assertEqual(self.measure(run, [1, 3])[0], [2])  # seeds 1 and 3 kept (theirs, same options)

    def test_a_finished_measurement_is_made_again_whole(self):
        with tempfile.TemporaryDirectory() as run:
            self.measure(run, [])
            ran, stale = self.measure(run, [])  # the mean is there now: every bed again
            self.assertEqual(ran, [1, 2, 3])
            self.assertEqual(stale, [False, False, False])

    def test_a_measurement_stopped_half_way_mixes_no_two(self):
        with tempfile.TemporaryDirectory() as run:
            self.measure(run, [])
            mean = os.path.join(run, "umf_ramp.json")
            ran, _ = self.measure(run, [], stop_at=2)  # measured again, killed in the second bed's ramp
            self.assertEqual(ran, [1, 2])
            self.assertTrue(os.path.exists(mean))  # the old mean stays for a driver until replaced whole
            ran, stale = self.measure(run, [])  # every bed again: none of the stopped one's or the first's
            self.assertEqual((ran, stale), ([1, 2, 3], [False, False, False]))

    def test_reuse_starts_no_simulation_and_names_what_is_missing(self):
        def no_spin_up(seed, G):
            raise AssertionError("--reuse spun a bed up")
        with tempfile.TemporaryDirectory() as run:
            argv = ["rfb_umf_ramp.py", "--seeds", "3", "--reuse", "--run-dir", run]
            with mock.patch.object(ramp, "spun_up_bed", no_spin_up), mock.patch.object(sys, "argv", argv), \
                    mock.patch.object(ramp, "reduced_bed_folder", lambda G, seed, quick: os.path.join(run, f"bed{seed}")):
                with self.assertRaises(SystemExit) as stop:
                    ramp.main()  # seed 1's ramp is missing
                self.assertIn("--reuse: no ramp in", str(stop.exception.code))
                os.makedirs(os.path.join(run, "seed1", "postProcessing"))
                open(os.path.join(run, "seed1", "postProcessing", "pressureDrop.dat"), "w").close()
                with mock.patch.object(ramp, "analyse", lambda folder, a, restart=None: one_ramp(a, 2.3, 2.2)):
                    with self.assertRaises(SystemExit) as stop:
                        ramp.main()  # seed 2's bed is missing
                self.assertIn("--reuse: the bed of seed 2 is missing", str(stop.exception.code))

    def test_bad_seed_options_are_refused(self):
        for args, message in ((["--seeds", "0"], "--seeds must be >= 1, got 0"),
                              (["--seeds", "3", "--restart", "bed.restart"], "--restart names one bed: give --seeds 1")):
            r = subprocess.run([sys.executable, SCRIPT] + args, capture_output=True, text=True)
            self.assertEqual(r.returncode, 1, args)
            self.assertIn(message, r.stderr)


if __name__ == "__main__":
    unittest.main()
