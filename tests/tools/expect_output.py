#!/usr/bin/python3
"""Run a command and check both its exit status and its output, for ctest tests of command-line
tools (ctest's PASS_REGULAR_EXPRESSION ignores the exit status, WILL_FAIL ignores the message).

  expect_output.py --status ok|error --match REGEX [--match REGEX ...] -- COMMAND [ARG ...]

--status ok: exit status 0; error: a non-zero status that is not a signal (a crash fails).
Every REGEX (Python syntax) must be found in stdout + stderr. An empty REGEX is refused."""
import argparse
import re
import subprocess
import sys


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--status", choices=("ok", "error"), required=True)
    p.add_argument("--match", action="append", required=True, metavar="REGEX")
    p.add_argument("command", nargs=argparse.REMAINDER)
    a = p.parse_args()
    command = a.command[1:] if a.command[:1] == ["--"] else a.command
    if not command:
        p.error("no command after --")
    if any(not m.strip() for m in a.match):
        p.error("an empty --match would match anything")
    try:
        r = subprocess.run(command, capture_output=True, text=True, errors="replace", timeout=600)
    except (OSError, subprocess.TimeoutExpired) as e:
        sys.exit(f"{command[0]}: {e}")
    out = r.stdout + r.stderr
    failures = []
    if a.status == "ok" and r.returncode != 0:
        failures.append(f"exit status {r.returncode}, expected 0")
    if a.status == "error" and (r.returncode == 0 or r.returncode < 0 or r.returncode > 128):
        failures.append(f"exit status {r.returncode}, expected a clean error (1-128, not a signal)")
    failures += [f"output lacks /{m}/" for m in a.match if not re.search(m, out)]
    if failures:
        sys.exit(f"{' '.join(command)}:\n  " + "\n  ".join(failures) + f"\noutput:\n{out[-3000:]}")
    print(f"{' '.join(command)}: exit {r.returncode}, output matches {len(a.match)} pattern(s)")


if __name__ == "__main__":
    main()
