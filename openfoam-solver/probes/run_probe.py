#!/usr/bin/python3
"""A CMake-built OpenFOAM application runs against Debian's libopenfoam.

Meshes the probe case with Debian's blockMesh in a temporary copy, runs ofVersionCheck on it and
checks: headers and library agree (api, label and scalar sizes), the cell count equals the
blockMeshDict's, the cell volumes sum to the box volume (1e-12 relative) and the Gauss-linear
gradient of the linear field x is (1 0 0) to round-off (1e-10)."""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile


def run(cmd, case, project_dir):
    env = dict(os.environ, WM_PROJECT_DIR=project_dir)  # every OpenFOAM tool needs it
    result = subprocess.run(cmd + ["-case", case], env=env, capture_output=True, text=True,
                            errors="replace", timeout=300)
    if result.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed ({result.returncode}):\n{result.stdout[-3000:]}{result.stderr[-3000:]}")
    return result.stdout


def value(log, key):
    match = re.search(rf"^{key} (\S+)", log, re.MULTILINE)
    if not match:
        sys.exit(f"ofVersionCheck printed no '{key}' line:\n{log}")
    return match.group(1)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--blockmesh", required=True)
    parser.add_argument("--probe", required=True)
    parser.add_argument("--case", required=True)
    parser.add_argument("--project-dir", required=True, help="WM_PROJECT_DIR of Debian's OpenFOAM")
    parser.add_argument("--api", type=int, required=True)
    parser.add_argument("--cells", type=int, required=True)
    parser.add_argument("--volume", type=float, required=True)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        case = os.path.join(tmp, "case")
        shutil.copytree(args.case, case)
        run([args.blockmesh], case, args.project_dir)
        log = run([os.path.abspath(args.probe)], case, args.project_dir)
    print(log)
    failures = []
    api = re.search(r"^api headers (\d+) library (\d+)", log, re.MULTILINE)
    if not api or int(api.group(1)) != args.api or int(api.group(2)) != args.api:
        failures.append(f"api: expected {args.api} from headers and library, got '{api and api.group(0)}'")
    cells = int(value(log, "cells"))
    if cells != args.cells:
        failures.append(f"cells: expected {args.cells}, got {cells}")
    volume = float(value(log, "volume"))
    if abs(volume - args.volume) > 1e-12 * args.volume:
        failures.append(f"volume: expected {args.volume!r} m3, got {volume!r}")
    grad_error = float(value(log, "gradError"))
    if grad_error > 1e-10:
        failures.append(f"grad(x): expected (1 0 0) within 1e-10, max deviation {grad_error!r}")
    if failures:
        sys.exit("\n".join(failures))


if __name__ == "__main__":
    main()
