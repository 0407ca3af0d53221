#!/usr/bin/python3
"""--coating of the coupled RFB driver: `--coating flux` and `--coating shadow` put fix
spray/coating's model into the case (couplingProperties, the DEM log), the spray's mass balance
holds in the run's coating.csv (sprayed = 1e-4 kg/s times the time the spray was on; deposited +
overspray = sprayed to round-off), and the results' manifest gives C_m in kg. `--spray-zone
vessel`: the DEM log defines the cone without `frame` (at rest in the rotating frame, turning
with the vessel) where the default turns it into the frame, and the bed, nearly at rest in the
frame, enters the turning cone less than half as often as the lab-fixed one it runs through
(coating.csv's entries). Short runs (3 ms, spray on after 1 ms) from a bed spun up for 0.1 s in
a temporary folder."""
import csv
import json
import os
import re
import sys
import tempfile

from rfbcoating.testing import run_logged, spun_up_bed

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
RATE = 1e-4  # kg/s, the driver's spray rate for flux and shadow


def run(command, log):
    run_logged(command, None, log)


def main():
    failures = []
    with tempfile.TemporaryDirectory() as work:
        bed = spun_up_bed(work)
        for model, keyword in (("flux", "flux 1e-4"), ("shadow", "shadow 1e-4 2000")):
            case = os.path.join(work, model)
            run([os.path.join(ROOT, "cases", "rfb-reduced", "Allrun"), "--umf", "annulus", "--end", "0.003",
                 "--coat-start", "0.001", "--coating", model, "--restart", os.path.join(bed, "bed_spunup.restart"),
                 "--run-dir", case], os.path.join(work, f"log.{model}"))
            props = open(os.path.join(case, "constant", "couplingProperties")).read()
            if not re.search(r'coatingModel\s+"' + keyword + '";', props):
                failures.append(f"--coating {model}: couplingProperties has no coatingModel \"{keyword}\"")
            if f"model {keyword} start" not in open(os.path.join(case, "log.liggghts"), errors="replace").read():
                failures.append(f"--coating {model}: the DEM log does not define fix spray/coating with 'model {keyword}'")
            rows = list(csv.DictReader(open(os.path.join(case, "postProcessing", "coating.csv"))))
            on = [r for r in rows if float(r["sprayedTotal"]) > 0]
            if not on:
                failures.append(f"--coating {model}: no row of coating.csv with the spray on")
                continue
            last = on[-1]
            sprayed, deposited, over = (float(last[k]) for k in ("sprayedTotal", "depositedTotal", "oversprayTotal"))
            # the spray opens at the first DEM step ending at or after 1 ms: sprayed = RATE x (t - t_on)
            if not (0.0 < sprayed <= RATE * 0.003 * (1 + 1e-9)):
                failures.append(f"--coating {model}: sprayedTotal {sprayed} kg not in (0, {RATE * 0.003}] kg")
            if abs(deposited + over - sprayed) > 1e-12 * sprayed:
                failures.append(f"--coating {model}: deposited {deposited} + overspray {over} != sprayed {sprayed}")
            if deposited <= 0:
                failures.append(f"--coating {model}: nothing deposited ({deposited} kg)")
            unit = json.load(open(os.path.join(case, "results", "manifest.json"))).get("cm_unit", "")
            if not unit.startswith("kg"):
                failures.append(f"--coating {model}: results/manifest.json cm_unit is '{unit}', not kg")
        entries = {}
        for zone in ("lab", "vessel"):
            case = os.path.join(work, "zone-" + zone)
            run([os.path.join(ROOT, "cases", "rfb-reduced", "Allrun"), "--umf", "annulus", "--end", "0.003",
                 "--coat-start", "0.001", "--spray-zone", zone, "--restart", os.path.join(bed, "bed_spunup.restart"),
                 "--run-dir", case], os.path.join(work, f"log.zone-{zone}"))
            turned = " frame frame model " in open(os.path.join(case, "log.liggghts"), errors="replace").read()
            if turned != (zone == "lab"):
                failures.append(f"--spray-zone {zone}: the DEM log defines fix spray/coating "
                                f"{'with' if turned else 'without'} 'frame frame'")
            rows = list(csv.DictReader(open(os.path.join(case, "postProcessing", "coating.csv"))))
            entries[zone] = float(rows[-1]["entries"]) if rows else 0.0
        if not (entries["lab"] > 0 and entries["vessel"] < 0.5 * entries["lab"]):
            failures.append(f"--spray-zone: entries into the zone, lab-fixed {entries['lab']:g}, turning with the vessel "
                            f"{entries['vessel']:g} (expected fewer than half)")
        print(f"coating_model_run: entries into the zone over 2 ms: lab-fixed {entries['lab']:g}, "
              f"turning with the vessel {entries['vessel']:g}")
    for f in failures:
        print("FAIL: " + f)
    print(f"coating_model_run: {'ok' if not failures else str(len(failures)) + ' failures'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
