#!/usr/bin/python3
"""Write RUN/results, the run in the results format rfb-results/1 (docs/results-format.md), from
what our drivers leave in a run folder, then read it back with rfbcoating.results.read: a folder
that does not read back stops the driver (exit 2).

  write_results.py RUN --kind rfb|fb|dem --case NAME [--G G] [--u0 U] [--u0-over-umf M] [--notes TEXT] [--out DIR]

rfb, fb (coupled, cfdDemFoam; times on the coupled run's clock, the DEM clock less clockOrigin):
  coating.csv        postProcessing/coating.csv of fix spray/coating (Cv, meanCoating, uncoatedFraction)
  particles_cm.csv   VTK-particles/tracked.txt: C_m of the 100 tracked particles every trackEvery steps
  circulation.csv    the paper's estimator on them (rfbcoating.circulation, gap a tenth of the vessel period)
  pressure_drop.csv  postProcessing/pressureDrop.dat
  radial_profile.csv rfb: solid fraction about the axis, mean over the particle dumps from the spray start
  bed_height.csv     rfb: bed thickness R - r_in (inner radius at half the plateau) per particle dump;
                     fb: bed surface, the 99th percentile of the particle centres' heights, per dump
dem (cases/rfb-dem, no gas: no pressure drop; times on the DEM clock, spray start = spin-up end):
  coating.csv        RUN/coating.csv; particles_cm.csv from bed_coated.dump (every particle, at the end);
  circulation.csv    empty (no C_m time series); radial_profile.csv from the last bed dump
"""
import argparse
import math
import os
import sys

import numpy as np

from rfbcoating import bed, circulation, coating, params, results
from rfbcoating.liggghts import dump_series, read_dump
from rfbcoating.openfoam import coupling_value, read_pressure_drop
from rfbcoating.results import ResultsError
from rfbcoating.runs import dem_clock, read_fix_coating, read_run_info

PROFILE_BIN = 0.0005  # m, a quarter particle diameter (cases/rfb-dem/postprocess.py)
CM_UNIT = "DEM steps in the spray zone (fix spray/coating model residence)"


def clock(dem_time, clock_origin):
    """The coupled run's clock from the DEM's, to the nanosecond (no step * dt rounding noise)."""
    return np.round(np.asarray(dem_time, dtype=float) - clock_origin, 9)


def fix_coating_rows(path, clock_origin):
    cols = read_fix_coating(path)
    if cols is None:
        return []
    return list(zip(clock(cols["time"], clock_origin), cols["Cv"], cols["meanCoating"], cols["uncoatedFraction"]))


def particle_dumps(run):
    """[(step, path)] of the coupled runs' particle dumps (VTK-particles/particles_<step>.txt)."""
    return [(s, p) for s, p in dump_series(os.path.join(run, "VTK-particles", "particles_*.txt"))
            if "final" not in os.path.basename(p)]


def tracked(run, dem_time, clock_origin, period):
    """(particles_cm rows, circulation rows, gap) of the run's tracked particles, on its clock."""
    gap = circulation.default_gap(period)
    cm_rows, interval_rows = circulation.tracked_rows(os.path.join(run, "VTK-particles", "tracked.txt"),
                                                      lambda step: clock(dem_time(step), clock_origin), gap)
    return cm_rows, interval_rows, gap


def rfb_bed(run, dumps, dem_time, clock_origin, coat_start, depth):
    """(radial profile rows, bed thickness rows) of the coupled RFB's dumps."""
    R = params.read()["R"]
    profiles, thickness, centres = [], [], None
    for step, path in dumps:
        t = clock(dem_time(step), clock_origin)
        b = read_dump(path)
        edges, phi, _ = bed.radial_profile(b["x"], b["z"], b["radius"], depth, R, PROFILE_BIN)
        thickness.append((t, R - bed.inner_radius(edges, phi)[0]))
        centres = 0.5 * (edges[1:] + edges[:-1])
        if t >= coat_start - 1e-12:
            profiles.append(phi)
    if not dumps:
        return None, None
    if not profiles:  # the run ends before the spray: the last dump's profile
        profiles = [phi]
    return list(zip(centres, np.mean(profiles, axis=0))), thickness


def fb_bed_height(dumps, dem_time, clock_origin):
    return [(clock(dem_time(step), clock_origin), float(np.percentile(read_dump(path)["z"], 99))) for step, path in dumps]


def coupled(run, a):
    value = lambda key: coupling_value(run, key)  # noqa: E731
    dt, clock_origin, coat_start = value("demTimeStep"), value("clockOrigin") or 0.0, value("coatStart") or 0.0
    if dt is None:
        raise ResultsError(os.path.join(run, "constant", "couplingProperties") + ": no demTimeStep")
    omega = value("vesselOmega") or 0.0
    period = 2 * math.pi / omega if omega else None
    dem_time = dem_clock(run, dt)  # not step x dt when the DEM step changed since step 0
    cm_rows, interval_rows, gap = tracked(run, dem_time, clock_origin, period)
    t, dp = read_pressure_drop(os.path.join(run, "postProcessing", "pressureDrop.dat"))
    dumps = particle_dumps(run)
    if a.kind == "rfb":
        profile, height = rfb_bed(run, dumps, dem_time, clock_origin, coat_start, value("depth"))
        height_meaning = "bed thickness R - r_in (m), r_in at half the plateau solid fraction"
    else:
        profile, height = None, fb_bed_height(dumps, dem_time, clock_origin) or None
        height_meaning = "bed surface (m above the distributor): 99th percentile of the particle centres' heights"
    particles = len(read_dump(dumps[-1][1])["id"]) if dumps else 0
    manifest = {"u0": value("superficialVelocity"), "particles": particles, "coating_start": coat_start,
                "dem_time_step": dt, "vessel_omega": omega, "circulation_gap": gap,
                "bed_height_meaning": height_meaning}
    tables = dict(coating=fix_coating_rows(os.path.join(run, "postProcessing", "coating.csv"), clock_origin),
                  particles_cm=cm_rows, circulation=interval_rows, pressure_drop=list(zip(t, dp)),
                  radial_profile=profile, bed_height=height)
    return manifest, tables


def dem_only(run, a):
    info = read_run_info(run)
    spinup, coat = float(info.get("spinup", 0)), float(info.get("coat", 0))
    coating_csv = os.path.join(run, "coating.csv")
    if coat > 0 and not os.path.exists(coating_csv):
        raise ResultsError("%s: missing, the run coated for %g s" % (coating_csv, coat))
    last = os.path.join(run, "bed_coated.dump")
    cm_rows = []
    if os.path.exists(last):
        b = read_dump(last)
        column = next((c for c in ("f_spray[1]", "v_cm") if c in b), None)
        if column is None:
            raise ResultsError("%s: no C_m column (f_spray[1] or v_cm)" % last)
        cm_rows = [(spinup + coat, int(i), float(c)) for i, c in zip(b["id"], b[column])]
    else:
        last = os.path.join(run, "bed_spunup.dump")
    b = read_dump(last)
    depth = float(info.get("depth", params.read()["depth0"]))
    edges, phi, _ = bed.radial_profile(b["x"], b["z"], b["radius"], depth, params.read()["R"], PROFILE_BIN)
    manifest = {"u0": None, "particles": len(b["id"]), "coating_start": spinup, "frame": info.get("frame")}
    tables = dict(coating=fix_coating_rows(coating_csv, 0.0) if coat > 0 else [], particles_cm=cm_rows,
                  circulation=[], radial_profile=list(zip(0.5 * (edges[1:] + edges[:-1]), phi)))
    return manifest, tables


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run")
    p.add_argument("--kind", choices=("rfb", "fb", "dem"), required=True)
    p.add_argument("--case", required=True, help="case name, e.g. rfb-reduced")
    p.add_argument("--solver", default=None, help="default cfdDemFoam (rfb, fb), liggghts-rfb (dem)")
    p.add_argument("--G", type=float, default=None, help="centrifugal acceleration at the wall in g (fb: 1)")
    p.add_argument("--u0", type=float, default=None, help="superficial gas velocity, m/s (default: couplingProperties)")
    p.add_argument("--u0-over-umf", type=float, default=None)
    p.add_argument("--notes", default="")
    p.add_argument("--cm-unit", default=CM_UNIT, help=f"unit of C_m in the manifest (default: {CM_UNIT})")
    p.add_argument("--out", default=None, help="default RUN/results")
    a = p.parse_args()
    out = a.out or os.path.join(a.run, "results")
    try:
        manifest, tables = (dem_only if a.kind == "dem" else coupled)(a.run, a)
        manifest = {"solver": a.solver or ("liggghts-rfb" if a.kind == "dem" else "cfdDemFoam"), "case": a.case,
                    "G": a.G if a.G is not None else (1.0 if a.kind == "fb" else None),
                    "u0": a.u0 if a.u0 is not None else manifest.pop("u0"), "u0_over_umf": a.u0_over_umf,
                    "particles": manifest.pop("particles"), "coating_start": manifest.pop("coating_start"),
                    "notes": a.notes, "cm_unit": a.cm_unit, "source": os.path.abspath(a.run), **manifest}
        results.write(out, manifest, **tables)
        back = results.read(out)
    except (ResultsError, OSError) as e:
        print("write_results.py: error: %s" % e, file=sys.stderr)
        sys.exit(2)
    print("write_results.py: %s (%s): %d coating rows, %d C_m samples, %d circulation intervals%s" % (
        out, results.FORMAT, len(back.coating["time"]), len(back.particles_cm["time"]), len(back.circulation["id"]),
        "" if back.pressure_drop is None else ", %d pressure-drop rows" % len(back.pressure_drop["time"])))


if __name__ == "__main__":
    main()
