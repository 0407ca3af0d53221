#!/usr/bin/python3
"""The coating count of an FB slice run from its particle positions, written as rfb-results/1.

    post.py RUN                  a DPMFoam run of ./Allrun (postProcessing/particles/*.vtp)
    post.py RUN --liggghts       a run of cases/fb-paper (VTK-particles/particles_<step>.txt,
                                 dumped every 100 DEM steps: --dump-every 100)

Both solvers get the same count (the residence model of fix spray/coating, paper eq. 19): a
particle is in the spray zone while its centre is inside the cone (coupling/SprayCone: with a the
axis and s = (p - apex).a, inside when 0 <= s <= H and |p - apex - s a| <= s tan(half-angle));
C_m grows by the sampling interval / the DEM step (1.5e-5 s) at every sample in the zone from the
spray start on (one sample stands for the interval that ends at it). The exact count adds one per
DEM step; the sampled one differs by less than one interval at each entry and exit (README.md,
"Coating count": measured on our run against the fix's own C_m with --check).

Times in results/ are on the gas clock (0 = the gas starts); particles are named by their
LIGGGHTS id in both (DPMFoam's parcels are matched to the positions file at the first sample and
then followed by origProc/origId). Writes RUN/results/ (coating at every sample, particles_cm
every 0.1 s and at the end, circulation by rfbcoating.circulation with the 10 ms gap, pressure
drop, bed height = 99th percentile of the centre heights at every sample) and RUN/summary.json.

--first-entries FILE also writes, for each --window (0.25 s) from the spray start, how the bed
feeds the spray zone: the particles that enter it for the first time (the fall of the never-coated
share, times N), the samples in the zone, and where the bubbles rise: the mean x of the particles
moving up faster than 0.3 m/s below 10 mm above the settled bed surface, and their share at x > 0;
the share never coated at each window's start and end, and the share that moved less than 5 mm in
x and in z over it; and into summary.json, the share of the never-coated particles (and of all)
whose median |x| over the second half of the coating time is beyond W/3 (the outer 20 mm of the
0.12 m box), and the largest of the windows' still shares.
It shows why the never-coated share, a first-passage statistic, differs more between two runs of a
chaotic bed than C_m's mean does (validation/results/fb-dpmfoam/REPORT.md).
"""
import argparse
import glob
import json
import math
import os
import re
import sys

import numpy as np
from scipy.spatial import cKDTree

from rfbcoating import circulation, coating, results
from rfbcoating import params as paper_params
from rfbcoating.openfoam import coupling_value
from rfbcoating.runs import dem_clock

DEM_STEP = 1.5e-5


class PostError(Exception):
    pass


# ------------------------------------------------------------------------------ readers

def read_vtp(path):
    """(time, points (N, 3), origId, origProc) of a vtkCloud file written with format ascii."""
    with open(path) as f:
        text = f.read()
    def array(name):
        m = re.search(r"<DataArray[^>]*Name='%s'[^>]*>(.*?)</DataArray>" % name, text, re.S)
        if not m:
            raise PostError("%s: no DataArray '%s' (vtkCloud with fields (origId origProc), format ascii)" % (path, name))
        return np.array(m.group(1).split(), dtype=float)
    t = float(array("TimeValue")[0])
    pts = array("Points").reshape(-1, 3)
    return t, pts, array("origId").astype(np.int64), array("origProc").astype(np.int64)


def dpmfoam_samples(run):
    files = glob.glob(os.path.join(run, "postProcessing", "particles", "kinematicCloud_*.vtp"))
    if not files:
        raise PostError("%s: no postProcessing/particles/kinematicCloud_*.vtp (vtkCloud of system/controlDict)" % run)
    files.sort(key=lambda p: int(re.findall(r"_(\d+)\.vtp$", p)[0]))
    with open(os.path.join(run, "constant", "kinematicCloudPositions")) as f:
        text = f.read()
    start = text.index("(", text.index("}") + 1)
    init = np.array([list(map(float, m.split())) for m in re.findall(r"\(([-0-9.eE+ ]+)\)", text[start:])])
    ids_file = np.loadtxt(os.path.join(run, "particle_ids.csv"), delimiter=",", skiprows=1, dtype=np.int64, ndmin=2)
    lig_id = ids_file[:, 1]
    times, frames, key_to_col = [], [], None
    depth = json.load(open(os.path.join(run, "run_info.json")))["depth"]
    for p in files:
        t, pts, oid, oproc = read_vtp(p)
        if key_to_col is None:
            if len(pts) != len(init):
                raise PostError("%s: %d parcels at the first sample, %d in the positions file" % (p, len(pts), len(init)))
            # parcels -> lines of the positions file, by nearest initial position (periodic in y)
            d, line = _nearest(init, pts, depth)
            if np.max(d) > 2e-4 or len(np.unique(line)) != len(line):
                raise PostError("%s: parcels do not match the positions file (largest distance %g m)" % (p, np.max(d)))
            key_to_col = {(int(a), int(b)): int(c) for a, b, c in zip(oproc, oid, line)}
        cols = np.array([key_to_col.get((int(a), int(b)), -1) for a, b in zip(oproc, oid)])
        frame = np.full((len(init), 3), np.nan)
        ok = cols >= 0
        frame[cols[ok]] = pts[ok]
        times.append(t)
        frames.append(frame)
    return np.array(times), np.array(frames), lig_id


def _nearest(ref, q, depth):
    """Nearest reference point of each query point, y periodic with period depth."""
    off = lambda a: np.column_stack([a[:, 0] + 1.0, np.mod(a[:, 1] + depth / 2, depth), a[:, 2] + 1.0])
    tree = cKDTree(off(ref), boxsize=[1e3, depth, 1e3])
    return tree.query(off(q))


def liggghts_samples(run, clock_origin):
    files = [p for p in glob.glob(os.path.join(run, "VTK-particles", "particles_*.txt"))
             if re.search(r"_(\d+)\.txt$", p)]
    if not files:
        raise PostError("%s: no VTK-particles/particles_*.txt" % run)
    files.sort(key=lambda p: int(re.findall(r"_(\d+)\.txt$", p)[0]))
    # LIGGGHTS' clock at a dump's step (not step x dt when the run's DEM step is not its bed's)
    dem_time = dem_clock(run, coupling_value(run, "demTimeStep") or DEM_STEP)
    times, frames, ids, cm_exact = [], [], None, []
    for p in files:
        with open(p) as f:
            lines = f.readlines()
        cols = lines[8].split()[2:]
        data = np.loadtxt(lines[9:], ndmin=2)
        data = data[np.argsort(data[:, cols.index("id")])]
        if ids is None:
            ids = data[:, cols.index("id")].astype(np.int64)
        elif not np.array_equal(ids, data[:, cols.index("id")]):
            raise PostError("%s: another set of particle ids than the first dump" % p)
        times.append(dem_time(int(lines[1])) - clock_origin)
        frames.append(data[:, [cols.index("x"), cols.index("y"), cols.index("z")]])
        cm_exact.append(data[:, cols.index("f_spray[1]")] if "f_spray[1]" in cols else np.zeros(len(ids)))
    return np.array(times), np.array(frames), ids, np.array(cm_exact)


# ------------------------------------------------------------------------------ the count

def inside_cone(pos, apex, axis, height, half_angle_deg):
    """coupling/SprayCone::contains for each point: 0 <= s <= H and distance <= s tan(angle)."""
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    rel = pos - np.asarray(apex, float)
    s = rel @ a
    dist = np.linalg.norm(rel - s[..., None] * a, axis=-1)
    return (s >= 0) & (s <= height) & (dist <= s * math.tan(math.radians(half_angle_deg)))


def coating_mass(times, frames, cone, coat_start):
    """C_m (samples x particles) in DEM steps: sample interval / DEM step per sample in the zone."""
    dt = np.diff(times, prepend=times[0] - np.median(np.diff(times)))
    inside = inside_cone(frames, cone["apex"], cone["axis"], cone["height"], cone["half_angle_deg"])
    inside &= ~np.isnan(frames[..., 0])
    counted = inside & (times[:, None] > coat_start + 1e-9)
    return np.cumsum(counted * (dt / DEM_STEP)[:, None], axis=0), inside


def first_entry_windows(times, frames, cms, inside, bed, coat_start, window, rise_speed=0.3, rise_above=0.01,
                        still_span=0.005):
    """Rows (window start, window end, first entries, zone samples, rising particle-samples, their
    mean x in m, their share at x > 0, the share never coated at the window's start and at its end,
    the share of the particles that moved less than still_span in x and in z over the window): the
    windows of length `window` from coat_start to the last sample (a last window shorter by more
    than 2 % is dropped: a run that ends 2.5 ms before a whole window keeps it)."""
    coated = cms > 0
    ever = coated[-1]
    first = np.where(ever, times[np.argmax(coated, axis=0)], np.inf)
    vz = np.diff(frames[..., 2], axis=0) / np.diff(times)[:, None]
    rows, a = [], coat_start
    while a + window <= times[-1] + 0.02 * window:
        w = (times > a + 1e-9) & (times <= a + window + 1e-9)
        wv = w[1:]  # the velocity between samples k and k+1 belongs to k+1
        x, z = frames[1:][wv][..., 0], frames[1:][wv][..., 2]
        rising = (vz[wv] > rise_speed) & (z < bed + rise_above)
        xr = x[rising]
        fx, fz = frames[w][..., 0], frames[w][..., 2]
        span = np.maximum(np.nanmax(fx, axis=0) - np.nanmin(fx, axis=0), np.nanmax(fz, axis=0) - np.nanmin(fz, axis=0))
        rows.append((a, a + window, int(np.count_nonzero((first > a + 1e-9) & (first <= a + window + 1e-9))),
                     int(np.count_nonzero(inside[w])), int(xr.size),
                     float(np.mean(xr)) if xr.size else float("nan"), float(np.mean(xr > 0)) if xr.size else float("nan"),
                     float(np.mean(first > a + 1e-9)), float(np.mean(first > a + window + 1e-9)),
                     float(np.mean(span < still_span))))
        a += window
    return rows


def pressure_drop_dpmfoam(run, rho, g, height):
    def series(name):
        rows = []
        for f in sorted(glob.glob(os.path.join(run, "postProcessing", name, "*", "surfaceFieldValue.dat")),
                        key=lambda p: float(os.path.basename(os.path.dirname(p)))):
            rows.append(np.loadtxt(f, comments="#", ndmin=2))
        if not rows:
            raise PostError("%s: no postProcessing/%s/*/surfaceFieldValue.dat" % (run, name))
        a = np.concatenate(rows)
        _, keep = np.unique(a[:, 0][::-1], return_index=True)  # a resumed piece overrides the earlier rows
        return a[::-1][keep]
    pin, pout = series("pInlet"), series("pOutlet")
    n = min(len(pin), len(pout))
    if not np.allclose(pin[:n, 0], pout[:n, 0]):
        raise PostError("%s: pInlet and pOutlet have different times" % run)
    # kinematic p with the gas head -> Pa without it (our solver's p has none)
    return pin[:n, 0], rho * (pin[:n, 1] - pout[:n, 1]) - rho * g * height


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--liggghts", action="store_true", help="a cases/fb-paper run (text dumps every 100 steps)")
    ap.add_argument("--coat-start", type=float, help="spray start, s on the gas clock (default: the run's)")
    ap.add_argument("--out", help="results folder (default RUN/results)")
    ap.add_argument("--until", type=float, help="use the samples up to this time only (s, gas clock)")
    ap.add_argument("--cm-every", type=float, default=0.1, help="interval of the particles_cm.csv rows, s (default 0.1)")
    ap.add_argument("--check", action="store_true", help="--liggghts: compare the sampled C_m with the fix's own")
    ap.add_argument("--first-entries", metavar="FILE", help="CSV of first entries into the zone and where the bubbles "
                    "rise, per --window from the spray start")
    ap.add_argument("--window", type=float, default=0.25, help="window of --first-entries, s (default 0.25)")
    a = ap.parse_args(argv)
    if not a.window > 0:
        sys.exit("post.py: --window must be > 0, got %g" % a.window)
    run = os.path.abspath(a.run)
    try:
        if a.liggghts:
            info = dict(l.strip().split("=", 1) for l in open(os.path.join(run, "run_info.txt")) if "=" in l)
            clock = float(info["settle"])
            bed = float(info["bed_height"])
            cone = {"apex": [0.0, 0.0, bed + float(info["cone_height"])], "axis": [0.0, 0.0, -1.0],
                    "height": float(info["cone_height"]), "half_angle_deg": float(info["half_angle"])}
            coat_start = float(info["coat_start"]) if a.coat_start is None else a.coat_start
            times, frames, ids, cm_exact = liggghts_samples(run, clock)
            pd = np.loadtxt(os.path.join(run, "postProcessing", "pressureDrop.dat"), comments="#", ndmin=2)
            pt, dp = pd[:, 0], pd[:, 1]
            manifest = {"solver": "cfdDemFoam + LIGGGHTS (model %s, %s voidage)" % (info["model"], info["voidage"]),
                        "case": "fb-paper --reduced", "G": 1.0, "u0": float(info["u0"]),
                        "u0_over_umf": float(info["multiple"]), "particles": int(info["N"])}
        else:
            info = json.load(open(os.path.join(run, "run_info.json")))
            cone, bed = info["cone"], info["bed_height"]
            coat_start = info["coating_start"] if a.coat_start is None else a.coat_start
            times, frames, ids = dpmfoam_samples(run)
            pt, dp = pressure_drop_dpmfoam(run, info["rho_gas"], info["g"], info["height"])
            manifest = {"solver": info["solver"], "case": "fb-dpmfoam", "G": 1.0, "u0": info["u0"],
                        "u0_over_umf": info["u0_over_umf"], "particles": int(frames.shape[1])}
    except (PostError, OSError, KeyError, ValueError) as e:
        sys.exit("post.py: %s" % e)
    if a.until is not None:
        keep = times <= a.until + 1e-9
        if a.liggghts:
            cm_exact = cm_exact[keep]
        times, frames = times[keep], frames[keep]
        pt, dp = pt[pt <= a.until + 1e-9], dp[pt <= a.until + 1e-9]
    if len(times) < 2:
        sys.exit("post.py: %s: fewer than two position samples%s" % (run, " up to --until" if a.until is not None else ""))
    sample = float(np.median(np.diff(times)))
    cms, inside = coating_mass(times, frames, cone, coat_start)
    after = times > coat_start + 1e-9
    rows_t = np.nonzero(after)[0]
    cm_times = sorted(set(np.nonzero(after)[0][::max(1, int(round(a.cm_every / sample)))]) | {len(times) - 1})
    cm_times = [k for k in cm_times if times[k] > coat_start]
    circ = circulation.interval_rows(times[after], cms[after], ids) if after.any() else []
    z = frames[..., 2]
    bed_h = [(float(times[k]), float(np.nanpercentile(z[k], 99))) for k in range(len(times))]
    manifest.update({"coating_start": coat_start,
                     "notes": "coating counted by cases/fb-dpmfoam/post.py from positions every %.4g s; "
                              "times on the gas clock; ids = LIGGGHTS ids" % sample,
                     "sample_interval_s": sample})
    out = a.out or os.path.join(run, "results")
    results.write(out, manifest,
                  coating=coating.coating_rows(times[rows_t], cms[rows_t]),
                  particles_cm=coating.particles_rows(times[cm_times], ids, cms[cm_times]),
                  circulation=circ, pressure_drop=list(zip(pt, dp)), bed_height=bed_h)
    if a.first_entries:
        rows = first_entry_windows(times, frames, cms, inside, bed, coat_start, a.window)
        tmp = a.first_entries + ".tmp"
        with open(tmp, "w") as f:
            f.write("t_start,t_end,first_entries,zone_samples,rising_samples,rising_mean_x,rising_share_right,"
                    "never_coated_start,never_coated_end,still_share\n")
            for r in rows:
                f.write("%.6g,%.6g,%d,%d,%d,%.6g,%.6g,%.6g,%.6g,%.6g\n" % r)
        os.replace(tmp, a.first_entries)  # never left half written
        # where the never-coated particles are: their median |x| over the second half of the
        # coating time, beyond a third of the box's half-width from the wall (|x| > W/3)
        late = times >= coat_start + 0.5 * (times[-1] - coat_start)
        never = cms[-1] == 0
        outer = np.nanmedian(np.abs(frames[late][..., 0]), axis=0) > 2.0 * paper_params.read()["R"] / 3.0
        extra = {"never_coated_outer_share": float(np.mean(outer[never])) if never.any() else None,
                 "outer_share": float(np.mean(outer)),
                 "still_share_max": max((r[9] for r in rows), default=None)}
    else:
        extra = {}
    iv = np.array([r[1] for r in circ])
    final = cms[-1]
    half = pt >= pt[-1] / 2
    # a run inside the repository is named from its root: committed summaries hold no machine's folders
    root = os.path.realpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    named = os.path.relpath(os.path.realpath(run), root) if os.path.realpath(run).startswith(root + os.sep) else run
    summary = {"run": named, "samples": int(len(times)), "sample_interval_s": sample, "t_end": float(times[-1]),
               "coating_start": coat_start, "cv_end": coating.cv(final), "never_coated_end": coating.never_coated(final),
               "mean_cm_end": coating.mean(final),
               "circulation_mean_s": float(iv.mean()) if len(iv) else None,
               "circulation_median_s": float(np.median(iv)) if len(iv) else None, "circulation_count": int(len(iv)),
               "dp_mean_second_half_Pa": float(np.mean(dp[half])), "dp_std_second_half_Pa": float(np.std(dp[half])),
               "bed_height_p99_mean_m": float(np.mean([v for t, v in bed_h if t >= times[-1] / 2])),
               "lost_particles": int(np.count_nonzero(np.isnan(frames[-1, :, 0]))), **extra}
    if a.liggghts and a.check:
        # the fix counts from its own spray start (coat_start of the run); compare on the same
        ex = cm_exact[-1]
        if a.coat_start is not None and abs(a.coat_start - float(info["coat_start"])) > 1e-9:
            sys.exit("post.py: --check needs the run's own spray start (%s s)" % info["coat_start"])
        rel = (final - ex) / max(np.mean(ex), 1e-300)
        summary["check_against_fix"] = {
            "mean_cm_fix": float(np.mean(ex)), "mean_cm_sampled": float(np.mean(final)),
            "cv_fix": coating.cv(ex), "cv_sampled": coating.cv(final),
            "never_coated_fix": coating.never_coated(ex), "never_coated_sampled": coating.never_coated(final),
            "per_particle_error_rms_over_mean": float(np.sqrt(np.mean(rel ** 2))),
            "per_particle_error_max_over_mean": float(np.max(np.abs(rel)))}
    with open(os.path.join(run, "summary.json") if a.out is None else out.rstrip("/") + ".summary.json", "w") as f:
        json.dump(summary, f, indent=1)
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()
