#!/usr/bin/python3
"""One bad-input case: liggghts-rfb must stop with a non-zero exit (not a crash, not a hang)
and an ERROR line that contains the expected text, which names the offending keyword, fix or
file (the case's third field in tests/bad_input/cases.txt; an empty one is refused)."""
import argparse
import os
import subprocess
import sys
import tempfile

BASE = """atom_style granular
atom_modify map array
newton off
communicate single vel yes
units si
region box block -0.05 0.05 -0.05 0.05 -0.05 0.05 units box
create_box 3 box
include {common}/paper_dem.in
include {common}/contact_law.in
create_atoms 1 single 0 0 0.01 units box
set atom 1 diameter 0.002 density 1373
fix integrate all nve/sphere
"""


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--binary", required=True)
    parser.add_argument("--cases", required=True)
    parser.add_argument("--case", required=True)
    args = parser.parse_args()
    cases = {}
    with open(args.cases) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                fields = line.rstrip("\n").split("|")
                if len(fields) != 3:
                    sys.exit(f"{args.cases}: '{line.strip()}' is not 'name|input lines|expected error text'")
                name, lines, expected = fields
                cases[name] = (lines.split(";"), expected)
    if args.case not in cases:
        sys.exit(f"no case '{args.case}' in {args.cases}")
    lines, expected = cases[args.case]
    if not expected.strip():
        sys.exit(f"case {args.case}: the expected error text is empty: it would match any error")
    common = os.path.join(os.path.dirname(os.path.abspath(args.cases)), "..", "..", "cases", "common")
    with tempfile.TemporaryDirectory() as work:
        script = os.path.join(work, "in.bad")
        with open(script, "w") as f:
            f.write(BASE.format(common=os.path.abspath(common)) + "\n".join(lines) + "\nrun 10\n")
        try:
            result = subprocess.run([os.path.abspath(args.binary), "-in", script, "-log", "none"],
                                    cwd=work, capture_output=True, text=True, errors="replace", timeout=60)
        except subprocess.TimeoutExpired:
            sys.exit("liggghts-rfb hung (no exit within 60 s)")
    output = result.stdout + result.stderr
    if result.returncode == 0:
        sys.exit(f"exit code 0: the bad input was accepted\n{output[-1500:]}")
    if result.returncode < 0 or result.returncode >= 128:
        sys.exit(f"crashed (exit {result.returncode}) instead of a clean error\n{output[-1500:]}")
    error_lines = [l for l in output.splitlines() if "ERROR" in l]
    if not error_lines:
        sys.exit(f"exit {result.returncode} without an ERROR line:\n" + "\n".join(output.splitlines()[-10:]))
    matching = [l for l in error_lines if expected in l]
    if not matching:
        sys.exit(f"the error does not say '{expected}'; it said:\n" + "\n".join(error_lines))
    print(f"ok: exit {result.returncode}: {matching[0]}")


if __name__ == "__main__":
    main()
