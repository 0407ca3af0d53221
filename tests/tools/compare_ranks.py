#!/usr/bin/python3
"""Coating totals must not depend on the number of MPI ranks.

Runs a fixed-path input with np = 1 and np = 2 and compares the CSV time series of each
spray/coating fix: counts (residence C_m, entries, particles in the zone) exactly; masses and
statistics to 1e-12 relative (their sums are taken in a different order). Each run must have
used the ranks asked for (LIGGGHTS' "MPI processor grid" line; the launcher is the build's,
rfbcoating.mpi)."""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

from rfbcoating import mpi

COMMON = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "cases", "common"))

EXACT = {"step", "entries", "inZone"}


def run(binary, script, np, out):
    cmd = [binary, "-in", script, "-var", "inputs", os.path.dirname(script), "-var", "common", COMMON, "-var", "out", out,
           "-log", os.path.join(out, "log.liggghts"), "-screen", os.path.join(out, "screen.txt")]
    result = subprocess.run(mpi.command(cmd, np), cwd=out, capture_output=True, text=True, errors="replace",
                            timeout=900)
    screen_path = os.path.join(out, "screen.txt")
    screen = open(screen_path, errors="replace").read() if os.path.exists(screen_path) else ""
    if result.returncode != 0:
        sys.exit(f"np = {np} failed ({result.returncode}):\n{screen[-2000:]}{result.stderr[-1000:]}")
    mpi.assert_ranks(screen, np, f"np = {np} ({screen_path})")


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--binary", required=True)
    parser.add_argument("--input", required=True)
    args = parser.parse_args()
    script = os.path.abspath(args.input)
    with tempfile.TemporaryDirectory() as one, tempfile.TemporaryDirectory() as two:
        run(os.path.abspath(args.binary), script, 1, one)
        run(os.path.abspath(args.binary), script, 2, two)
        failures = []
        for name in ("residence", "flux", "shadow"):
            a, b = rows(os.path.join(one, name + ".csv")), rows(os.path.join(two, name + ".csv"))
            if len(a) != len(b) or not a:
                sys.exit(f"{name}: {len(a)} rows with np = 1, {len(b)} with np = 2")
            if float(a[-1]["depositedTotal"]) <= 0 or float(a[-1]["entries"]) < 10:
                sys.exit(f"{name}: nothing was coated; the comparison would prove nothing")
            for ra, rb in zip(a, b):
                for key in ra:
                    x, y = float(ra[key]), float(rb[key])
                    if key in EXACT:
                        ok = x == y
                    else:
                        ok = abs(x - y) <= 1e-12 * max(abs(x), abs(y)) + 1e-300
                    if not ok:
                        failures.append(f"{name} step {ra['step']} {key}: np1 {ra[key]} np2 {rb[key]}")
            last = a[-1]
            print(f"{name}: step {last['step']} entries {last['entries']} deposited {last['depositedTotal']}"
                  f" Cv {last['Cv']} mean circulation {last['meanCirculationTime']} s")
    if failures:
        sys.exit("np = 1 and np = 2 differ:\n" + "\n".join(failures[:20]))
    print("np = 1 and np = 2 agree")


if __name__ == "__main__":
    main()
