#!/usr/bin/python3
"""--preset of the coupled RFB driver: `--preset fast` writes the settings of the study's fast
point (validation/results/work_precision/work_precision.json, presets.fast.options) into the case
(couplingProperties, the mesh), so that the driver's preset cannot drift from what the study
chose, and the study's measured speed and errors into summary.txt; an explicit option wins over
the preset (`--preset accurate --steps 7`: the reference's 24 radial cells and divided, smoothed
voidage, but 7 steps; `--skin` reaches LIGGGHTS' neighbor command); the FB driver's fast preset
and --skin the same. Short runs (RFB 3 ms from a bed spun up for 0.1 s, FB 10 ms from a bed settled
for 0.05 s) in a temporary folder."""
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


# what each option of a study point writes into constant/couplingProperties
ENTRIES = {"--dem-dt": "demTimeStep", "--steps": "demStepsPerCfdStep", "--voidage": "voidageMethod",
           "--voidage-smoothing": "voidageSmoothingLength", "--kn": "knOverride",
           "--skin": "skinOverride"}


def same(a, b):
    try:
        return float(a) == float(b)
    except (TypeError, ValueError):
        return a == b


def check_point(case, options, label):
    """The failures of the case folder against a study point's options (--radial-cells: the mesh)."""
    failures = []
    words = options.split()
    for option, value in zip(words[::2], words[1::2]):
        if option == "--radial-cells":
            if f"({value} 10 1)" not in open(os.path.join(case, "system", "blockMeshDict")).read():
                failures.append(f"{label}: the mesh has not {value} radial cells (blocks ({value} 10 1))")
        elif option in ENTRIES:
            if not same(entry(case, ENTRIES[option]), value):
                failures.append(f"{label}: {ENTRIES[option]} is {entry(case, ENTRIES[option])}, not {value} ({option})")
        else:
            failures.append(f"{label}: the study's option {option} is not checked here (add it to ENTRIES)")
    return failures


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
        chosen = study["presets"]["fast"]
        if chosen is None:
            failures.append("the study chose no fast point (presets.fast is null)")
        else:
            failures += check_point(fast, chosen["options"], f"--preset fast (the study's {chosen['point']})")
        summary = open(os.path.join(fast, "summary.txt")).read()
        speed = f"{(chosen or {}).get('speedup_vs_paper', float('nan')):.2f}x the paper's speed"
        if "preset fast" not in summary or speed not in summary:
            failures.append(f"summary.txt does not report the fast preset's measured '{speed}':\n{summary[-600:]}")
        # the results' clock: the fast preset's DEM step is not the spun-up bed's, so the dumps' times
        # are LIGGGHTS' clock (rfbcoating.runs.dem_clock), not step x dt (which put them 0.2 s late)
        for table in ("bed_height", "particles_cm"):
            with open(os.path.join(fast, "results", table + ".csv")) as f:
                first = float(f.readlines()[1].split(",")[0])
            if abs(first) > 1e-4:
                failures.append(f"fast: results/{table}.csv starts at t = {first} s, not at the coupled run's start (0)")
        accurate = os.path.join(work, "accurate")
        run(common + ["--preset", "accurate", "--steps", "7", "--skin", "0.0012", "--run-dir", accurate], os.path.join(work, "log.accurate"))
        # the reference's options, the coupling interval replaced by the explicit --steps 7
        words = study["presets"]["accurate"]["options"].split()
        pairs = dict(zip(words[::2], words[1::2]))
        pairs["--steps"] = "7"
        failures += check_point(accurate, " ".join(f"{k} {v}" for k, v in pairs.items()), "--preset accurate --steps 7")
        # the FB driver takes the same preset (the springs, DEM step and coupling interval of the
        # study's fast point) and --skin (its box walls' file has its own default): 10 ms from a bed
        # settled for 0.05 s (two samples of the tracked particles)
        fb = os.path.join(work, "fb")
        run([os.path.join(ROOT, "cases", "fb-paper", "Allrun"), "--reduced", "--preset", "fast", "--skin", "0.0012",
             "--settle", "0.05", "--settle-dir", os.path.join(work, "fb-settle"), "--end", "0.01", "--run-dir", fb],
            os.path.join(work, "log.fb"))
        fast_words = (chosen or {}).get("options", "").split()
        fast_pairs = list(zip(fast_words[::2], fast_words[1::2]))
        if chosen is not None:  # the FB keeps its --cell
            failures += check_point(fb, " ".join(f"{o} {v}" for o, v in fast_pairs if o != "--radial-cells"), "FB --preset fast")
        # --skin reaches LIGGGHTS' neighbor command (the walls' file keeps its own default otherwise)
        fast_skin = dict(fast_pairs).get("--skin", "0.0005")
        for case, skin in ((accurate, "0.0012"), (fast, fast_skin), (fb, "0.0012")):
            # LIGGGHTS' log echoes the neighbor command with the variable expanded; cfdDemFoam hands the
            # value over at full precision (0.0012 as 0.0011999999999999999)
            log = open(os.path.join(case, "log.liggghts"), errors="replace").read()
            for what, pattern in (("neighbor command", r"^neighbor ([0-9.eE+-]+) bin$"), ("printed skin", r"^neighbour skin: (\S+) m$")):
                found = re.findall(pattern, log, re.M)
                if not found or abs(float(found[-1]) - float(skin)) > 1e-12 * float(skin):
                    failures.append(f"{os.path.basename(case)}: log.liggghts' {what} gives the skin {found or 'nowhere'}, not {skin} m")
    for f in failures:
        print("FAIL: " + f)
    print(f"preset_run: {'ok' if not failures else str(len(failures)) + ' failures'}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
