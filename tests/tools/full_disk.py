#!/usr/bin/python3
"""A coupled run that fills its disk must stop with a message that names the file it could not
write, with a non-zero exit (not a signal, not a hang), and leave what it wrote complete:
pressureDrop.dat whole lines only, checkpoints/latest (if any) complete and naming a checkpoint
whose restart and info files are there. The disk: a tmpfs of a few hundred kB mounted on a temporary folder (root);
where mounting is not allowed the test is skipped (exit 77).

  full_disk.py --solver cfdDemFoam [--blockmesh blockMesh] [--project-dir /usr/share/openfoam]"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(HERE, "..", "cases", "single_particle")
COMMON = os.path.abspath(os.path.join(HERE, "..", "..", "cases", "common"))
SIZE = "400k"


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--solver", required=True)
    p.add_argument("--blockmesh", default="/usr/bin/blockMesh")
    p.add_argument("--project-dir", default="/usr/share/openfoam")
    a = p.parse_args()
    env = dict(os.environ, WM_PROJECT_DIR=a.project_dir)
    with tempfile.TemporaryDirectory() as work:
        disk = os.path.join(work, "disk")
        os.makedirs(disk)
        mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={SIZE}", "tmpfs", disk], capture_output=True, text=True)
        if mounted.returncode != 0:
            print(f"skipped: cannot mount a small tmpfs ({mounted.stderr.strip() or 'not root?'})")
            sys.exit(77)
        try:
            status = run(a, env, disk, "full")
            # the same case on a folder that cannot be written at all (root ignores modes: a
            # read-only remount)
            subprocess.run(["umount", disk], capture_output=True)
            subprocess.run(["mount", "-t", "tmpfs", "-o", "size=4m", "tmpfs", disk], check=True)
            status |= run(a, env, disk, "read-only")
        finally:
            subprocess.run(["umount", disk], capture_output=True)
        sys.exit(status)


def run(a, env, disk, kind):
    """kind full: the disk fills during the run; read-only: nothing can be written from the start."""
    case = os.path.join(disk, "case")
    shutil.copytree(CASE, case)
    with open(os.path.join(case, "DEM", "particles.in"), "w") as f:
        f.write(f"include {COMMON}/paper_dem.in\ninclude {COMMON}/contact_law.in\n"
                'if "${resumed} == 0" then "create_atoms 1 single 0.005 0.005 0.05 units box" '
                '"set atom 1 diameter 0.002 density 1373"\nfix integr all nve/sphere\n')
    control = os.path.join(case, "system", "controlDict")
    text = open(control).read()
    # written every CFD step for 10 s: far more than the disk holds
    text = text.replace("endTime         0.1;", "endTime         10;").replace("writeInterval   0.1;", "writeInterval   0.001;")
    open(control, "w").write(text)
    subprocess.run([a.blockmesh, "-case", case], env=env, capture_output=True, check=True)
    if kind == "read-only":
        subprocess.run(["mount", "-o", "remount,ro", disk], check=True)
    try:
        r = subprocess.run([os.path.abspath(a.solver), "-case", case], env=env, capture_output=True, text=True,
                           errors="replace", timeout=300)
    except subprocess.TimeoutExpired:
        print(f"FAIL ({kind}): cfdDemFoam hung (no exit within 300 s)")
        return 1
    out = r.stdout + r.stderr
    failures = []
    if r.returncode == 0:
        failures.append("exit 0")
    elif r.returncode < 0 or r.returncode >= 128:
        failures.append(f"killed by a signal (status {r.returncode}) instead of a clean error")
    named = re.search(r"(cannot write|cannot open|could not open|Cannot open)[^\n]*" + re.escape(disk) + r"[^\n]*", out)
    if not named:
        failures.append("no message naming the file it could not write:\n" + out[-1500:])
    drop = os.path.join(case, "postProcessing", "pressureDrop.dat")
    if os.path.exists(drop):
        data = open(drop, "rb").read()
        if data and not data.endswith(b"\n"):
            failures.append("pressureDrop.dat ends with a half-written row")
        for line in data.decode(errors="replace").splitlines()[1:]:
            if len(line.split()) != 2:
                failures.append(f"pressureDrop.dat has an incomplete row '{line}'")
                break
    latest = os.path.join(case, "checkpoints", "latest")
    if os.path.exists(latest):
        # "time T / step S / restart FILE" (docs/checkpoints.md), written whole and renamed
        fields = dict(line.split(" ", 1) for line in open(latest).read().splitlines() if " " in line)
        restart = fields.get("restart", "")
        info = restart[:-len(".restart")] + ".info" if restart.endswith(".restart") else ""
        if not {"time", "step", "restart"} <= fields.keys():
            failures.append(f"checkpoints/latest is incomplete: {fields}")
        elif not os.path.exists(restart) or os.path.getsize(restart) == 0:
            failures.append(f"checkpoints/latest names {restart}, which is missing or empty")
        elif not os.path.exists(info) or "step " + fields["step"] not in open(info).read():
            failures.append(f"checkpoints/latest names {restart}, whose info file {info} is missing or incomplete")
    for f in failures:
        print(f"FAIL ({kind}): " + f)
    if not failures:
        print(f"ok ({kind}): exit {r.returncode}: " + named.group(0))
    return 1 if failures else 0


if __name__ == "__main__":
    main()
