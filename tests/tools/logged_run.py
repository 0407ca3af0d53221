"""Run a command for a test, its output kept in a log file; stop the test with the tail of
that output when the command fails."""
import subprocess
import sys


def run(command, env, log, timeout=900):
    """stdout of command (env: its environment, None for ours); exits on a non-zero status."""
    result = subprocess.run(command, env=env, capture_output=True, text=True, errors="replace", timeout=timeout)
    with open(log, "w") as f:
        f.write(result.stdout + result.stderr)
    if result.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({result.returncode}):\n{(result.stdout + result.stderr)[-3000:]}")
    return result.stdout
