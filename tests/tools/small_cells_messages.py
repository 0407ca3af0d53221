#!/usr/bin/python3
"""Cells smaller than the particles: what cfdDemFoam says, and that its cure works.

A bed spun up for 0.1 s (cases/rfb-dem, in a temporary folder) is frozen in the RFB annulus on 48
uniform radial cells (0.83 mm, 0.42 d) at u0 = 1 m/s (validation/packed_annulus_ergun.py, whose
--study found these runs stop):
  centre, unsmoothed   the run must stop with the FATAL voidage <= 0 error, which must name
                       voidageSmoothingLength among the cures;
  divided, unsmoothed  cells far below any packing (voidage < 0.05): the warning must be given once;
                       when the run then stops on a floating-point trap, the trap's message must
                       carry the same note (the lowest voidage and the cures);
  centre, smoothed over 2 mm (one particle diameter): the run must end (exit 0) without that
                       warning.

  tests/tools/small_cells_messages.py [--solver build/bin/cfdDemFoam] [--keep DIR]"""
import argparse
import os
import subprocess
import sys

from rfbcoating.testing import spun_up_bed, work_folder

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

NOTE = "below any packing of spheres"


def run(solver, dump, work, method, smoothing):
    command = ["/usr/bin/python3", os.path.join(ROOT, "validation", "packed_annulus_ergun.py"), "--dump", dump,
               *(["--solver", solver] if solver else []),
               "--nr", "48", "--grading", "1", "--voidage-method", method, "--smoothing", repr(smoothing),
               "--keep", os.path.join(work, f"{method}-{smoothing}")]
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "python") + os.pathsep + os.environ.get("PYTHONPATH", ""))
    result = subprocess.run(command, capture_output=True, text=True, errors="replace", timeout=900, env=env)
    with open(os.path.join(work, f"{method}-{smoothing}", "case", "log.cfdDemFoam"), errors="replace") as f:
        log = f.read()
    return result.returncode, result.stdout + result.stderr, log


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--solver", help="cfdDemFoam (default: the build's)")
    p.add_argument("--keep", metavar="DIR", help="run in DIR and keep it")
    a = p.parse_args()
    failures = []
    with work_folder(a.keep, "small-cells-") as work:
        dump = os.path.join(spun_up_bed(work), "bed_spunup.dump")

        status, out, log = run(a.solver, dump, work, "centre", 0.0)
        if status == 0 or "voidage <= 0 in" not in log or "voidageSmoothingLength" not in log.split("voidage <= 0 in")[1][:600]:
            failures.append(f"centre on 48 cells: expected the voidage <= 0 stop naming voidageSmoothingLength "
                            f"(exit {status}):\n{out[-1500:]}")
        else:
            print("centre, 48 cells: stops with the voidage <= 0 error that names voidageSmoothingLength")

        status, out, log = run(a.solver, dump, work, "divided", 0.0)
        if log.count("(reported once; the progress lines give the lowest voidage)") != 1:
            failures.append(f"divided on 48 cells: expected the nearly-full-cell warning once:\n{log[-2000:]}")
        elif "floating-point exception" in log and NOTE not in log.split("floating-point exception")[1]:
            failures.append(f"divided on 48 cells: the floating-point trap's message lacks the note:\n{log[-2000:]}")
        else:
            print(f"divided, 48 cells: warned once (exit {status}"
                  + (", the trap's message carries the note)" if "floating-point exception" in log else ")"))

        status, out, log = run(a.solver, dump, work, "centre", 0.002)
        if status != 0 or NOTE in log:
            failures.append(f"centre on 48 cells smoothed over 2 mm: expected a clean end (exit {status}, "
                            f"note {'given' if NOTE in log else 'absent'}):\n{out[-1500:]}")
        else:
            print("centre, 48 cells, smoothed over 2 mm: ends without the warning")
        if failures:
            sys.exit("FAIL: " + "\n".join(failures))
    print("small cells: the messages and the cure hold")


if __name__ == "__main__":
    main()
