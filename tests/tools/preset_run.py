#!/usr/bin/python3
"""--preset of the coupled RFB driver: `--preset fast` writes the fast preset's DEM step and DEM
steps per CFD step into the case (couplingProperties) and the study's measured speed and errors
into summary.txt; an explicit option wins over the preset (`--preset accurate --steps 7`: the
accurate preset's 24 radial cells and divided voidage, but 7 steps). Short runs (3 ms) from a bed
spun up for 0.1 s in a temporary folder."""
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
STUDY = os.path.join(ROOT, "validation", "results", "work_precision", "work_precision.json")


def run(command, log):
    with open(log, "w") as f:
        r = subprocess.run(command, stdout=f, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, timeout=900)
    if r.returncode != 0:
        sys.exit(f"FAIL: {' '.join(command)} exited {r.returncode}:\n" + open(log).read()[-2000:])


def entry(case, name):
    m = re.search(r"^\s*" + name + r"\s+([^;\s]+);", open(os.path.join(case, "constant", "couplingProperties")).read(), re.M)
    return m.group(1) if m else None


def main():
    study = json.load(open(STUDY))
    failures = []
    with tempfile.TemporaryDirectory() as work:
        bed = os.path.join(work, "bed")
        run([os.path.join(ROOT, "cases", "rfb-dem", "Allrun"), "--spinup", "0.1", "--coat", "0", "--run-dir", bed],
            os.path.join(work, "log.bed"))
        common = [os.path.join(ROOT, "cases", "rfb-reduced", "Allrun"), "--umf", "annulus", "--end", "0.003",
                  "--restart", os.path.join(bed, "bed_spunup.restart")]
        fast = os.path.join(work, "fast")
        run(common + ["--preset", "fast", "--run-dir", fast], os.path.join(work, "log.fast"))
        want = {"demTimeStep": "3e-05", "demStepsPerCfdStep": "5", "voidageMethod": "centre"}
        for name, value in want.items():
            if entry(fast, name) != value:
                failures.append(f"--preset fast: {name} is {entry(fast, name)}, not {value}")
        summary = open(os.path.join(fast, "summary.txt")).read()
        speed = f"{study['presets']['fast']['speedup_vs_paper']:.2f}x the paper's speed"
        if "preset fast" not in summary or speed not in summary:
            failures.append(f"summary.txt does not report the fast preset's measured '{speed}':\n{summary[-600:]}")
        accurate = os.path.join(work, "accurate")
        run(common + ["--preset", "accurate", "--steps", "7", "--run-dir", accurate], os.path.join(work, "log.accurate"))
        want = {"demTimeStep": "7.5e-06", "demStepsPerCfdStep": "7", "voidageMethod": "divided", "voidageSmoothingLength": "0.002"}
        for name, value in want.items():
            if entry(accurate, name) != value:
                failures.append(f"--preset accurate --steps 7: {name} is {entry(accurate, name)}, not {value}")
        mesh = open(os.path.join(accurate, "system", "blockMeshDict")).read()
        if "(24 10 1)" not in mesh:
            failures.append("--preset accurate: the mesh has not 24 radial cells (blocks (24 10 1))")
    for f in failures:
        print("FAIL: " + f)
    print(f"preset_run: {'ok' if not failures else str(len(failures)) + ' failures'}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
