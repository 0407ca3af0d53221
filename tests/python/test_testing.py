#!/usr/bin/python3
"""rfbcoating.testing.run_logged: a command's output kept in its log, stdout returned; a failing
command stops the check with its status and the tail of its output. (make_annulus_case needs
blockMesh: the solver tests run it, e.g. tests/tools/gas_frame_swirl.py.)"""
import os
import tempfile
import unittest

from rfbcoating.testing import run_logged


class RunLogged(unittest.TestCase):
    def test_output_in_the_log(self):
        with tempfile.TemporaryDirectory() as tmp:
            log = os.path.join(tmp, "log.sh")
            out = run_logged(["/bin/sh", "-c", "echo out; echo err >&2"], None, log)
            self.assertEqual(out, "out\n")
            with open(log) as f:
                self.assertEqual(f.read(), "out\nerr\n")

    def test_failure_stops_with_the_tail(self):
        with tempfile.TemporaryDirectory() as tmp:
            with self.assertRaises(SystemExit) as stop:
                run_logged(["/bin/sh", "-c", "echo broken >&2; exit 3"], dict(os.environ), os.path.join(tmp, "log"))
        self.assertIn("failed (3)", str(stop.exception))
        self.assertIn("broken", str(stop.exception))


if __name__ == "__main__":
    unittest.main()
