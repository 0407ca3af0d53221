#!/usr/bin/python3
"""liggghts-rfb must behave exactly like /usr/bin/liggghts on a stock input (no style of ours).

Runs both on the same input (serially, or on N ranks with the build's MPI launcher,
rfbcoating.mpi), checks that each run used the N ranks asked for (LIGGGHTS' "MPI
processor grid" line) and compares their dumps byte for byte. Exit 0 when identical; 1 with the
first differing line, or when a run failed or used another number of ranks."""
import argparse
import os
import subprocess
import sys
import tempfile

from rfbcoating import mpi

COMMON = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "cases", "common"))


def run(binary, script, inputs, workdir, np):
    dump = os.path.join(workdir, "dump.txt")
    cmd = [binary, "-in", script, "-var", "inputs", inputs, "-var", "common", COMMON, "-var", "dump", dump,
           "-log", os.path.join(workdir, "log.liggghts"), "-screen", os.path.join(workdir, "screen.txt")]
    result = subprocess.run(mpi.command(cmd, np), cwd=workdir, timeout=600, capture_output=True, text=True,
                            errors="replace")
    screen_path = os.path.join(workdir, "screen.txt")
    screen = open(screen_path, errors="replace").read() if os.path.exists(screen_path) else ""
    if result.returncode != 0:
        sys.exit(f"{binary} failed with exit code {result.returncode}:\n{screen[-2000:]}{result.stderr[-2000:]}")
    mpi.assert_ranks(screen, np, f"{binary} ({screen_path})")
    with open(dump) as f:
        return f.read().splitlines()


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--ours", required=True)
    parser.add_argument("--stock", default="/usr/bin/liggghts")
    parser.add_argument("--input", required=True)
    parser.add_argument("--np", type=int, default=1)
    args = parser.parse_args()
    inputs = os.path.dirname(os.path.abspath(args.input))
    with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
        stock = run(args.stock, os.path.abspath(args.input), inputs, a, args.np)
        ours = run(os.path.abspath(args.ours), os.path.abspath(args.input), inputs, b, args.np)
    atoms = sum(1 for line in stock if line and line[0].isdigit() and len(line.split()) == 10)
    if atoms == 0:
        sys.exit("stock dump holds no particle rows: the comparison would prove nothing")
    for number, (s, o) in enumerate(zip(stock, ours), 1):
        if s != o:
            sys.exit(f"dumps differ at line {number}:\n  stock: {s}\n  ours:  {o}")
    if len(stock) != len(ours):
        sys.exit(f"dumps differ in length: stock {len(stock)} lines, ours {len(ours)}")
    print(f"identical: {len(stock)} dump lines, {atoms} particle rows, np = {args.np}")


if __name__ == "__main__":
    main()
