#!/usr/bin/python3
"""rfbcoating stops a script of one checkout that imports it from another (rfbcoating/__init__.py,
_one_checkout): the package would find the other checkout's beds and build."""
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
PACKAGE = os.path.realpath(os.path.join(HERE, "..", "..", "python"))
SCRIPT = "import rfbcoating\nprint('imported')\n"


def run(script_path, cwd):
    env = dict(os.environ, PYTHONPATH=PACKAGE)
    return subprocess.run([sys.executable, script_path], capture_output=True, text=True, env=env, cwd=cwd)


class OneCheckout(unittest.TestCase):
    def test_a_script_of_another_checkout_stops_naming_both(self):
        with tempfile.TemporaryDirectory() as other:
            os.makedirs(os.path.join(other, "python", "rfbcoating"))
            open(os.path.join(other, "python", "rfbcoating", "__init__.py"), "w").close()
            os.makedirs(os.path.join(other, "validation"))
            script = os.path.join(other, "validation", "study.py")
            with open(script, "w") as f:
                f.write(SCRIPT)
            r = run(script, other)
            self.assertNotEqual(r.returncode, 0)
            self.assertNotIn("imported", r.stdout)
            self.assertIn(os.path.realpath(other), r.stderr)
            self.assertIn(os.path.dirname(PACKAGE), r.stderr)
            self.assertIn("PYTHONPATH=", r.stderr)

    def test_a_script_of_this_checkout_or_of_none_imports(self):
        with tempfile.TemporaryDirectory() as nowhere:
            script = os.path.join(nowhere, "loose.py")
            with open(script, "w") as f:
                f.write(SCRIPT)
            self.assertEqual(run(script, nowhere).stdout.strip(), "imported")
        # this test file is in this checkout: its own import of the package went through
        r = subprocess.run([sys.executable, "-c", "import rfbcoating; print('imported')"], capture_output=True,
                           text=True, env=dict(os.environ, PYTHONPATH=PACKAGE))
        self.assertEqual(r.stdout.strip(), "imported")


if __name__ == "__main__":
    import rfbcoating  # noqa: F401  (the check of this very file, in this checkout)
    unittest.main()
