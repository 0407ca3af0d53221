"""rfb-import: results of another solver into rfb-results/1 (docs/results-format.md#importers).

  rfb-import dumps PATTERN --dt DT [--id id] [--cm f_spray[1]] --out DIR [manifest options]
      a LIGGGHTS text-dump series (one snapshot per file, e.g. 'post/dump_*.txt', or one file of
      many snapshots) with an id and a C_m column; time = step * DT (+ --time-offset)
  rfb-import csv --table NAME FILE MAPPING [--table ...] --out DIR [manifest options]
      plain CSV files with their own column names: NAME one of the format's tables
      (particles_cm, coating, circulation, pressure_drop, radial_profile, bed_height), MAPPING
      format=source pairs, e.g. --table particles_cm samples.csv time=t,id=pid,cm=mass
      (a column not mapped is read under its format name)

coating.csv is computed from the C_m samples (rfbcoating.coating) and circulation.csv by the
paper's estimator (rfbcoating.circulation, --gap) unless given. Manifest options: --solver,
--case, --G, --u0, --u0-over-umf, --particles (default: the ids seen), --coating-start (default
0), --notes. Exit 2 with the file and column on bad input.
"""
import argparse
import os
import sys

import numpy as np

from . import circulation, coating, results
from .liggghts import dump_series, read_dump, read_snapshots
from .results import ResultsError


def derived_tables(times, ids, cms, gap):
    """particles_cm, coating and circulation rows of C_m samples (samples x particles)."""
    return dict(particles_cm=coating.particles_rows(times, ids, cms), coating=coating.coating_rows(times, cms),
                circulation=circulation.interval_rows(times, cms, ids, gap))


def samples_from_dumps(pattern, id_column, cm_column):
    """(steps, ids, cms) of a dump series: one file of many snapshots, or one snapshot per file."""
    files = dump_series(pattern)
    if not files and os.path.isfile(pattern):
        steps, rows, ids = read_snapshots(pattern, cm_column)
        return np.array(steps), ids, np.array(rows)
    if not files:
        raise ResultsError("%s: no dump file matches" % pattern)
    steps, rows, ids = [], [], None
    for step, path in files:
        d = read_dump(path)
        for c in (id_column, cm_column):
            if c not in d:
                raise ResultsError("%s: no column '%s' (columns %s)" % (path, c, " ".join(d)))
        order = np.argsort(d[id_column])
        these = d[id_column][order].astype(int)
        if ids is None:
            ids = these
        elif not np.array_equal(ids, these):
            raise ResultsError("%s: other particles than in %s" % (path, files[0][1]))
        steps.append(step)
        rows.append(d[cm_column][order])
    return np.array(steps), ids, np.array(rows)


def samples_from_table(cols, path):
    """(times, ids, cms) of particles_cm columns; every sampled time must hold the same ids."""
    times = np.unique(cols["time"])
    ids = np.unique(cols["id"])
    cms = np.full((len(times), len(ids)), np.nan)
    cms[np.searchsorted(times, cols["time"]), np.searchsorted(ids, cols["id"])] = cols["cm"]
    if np.isnan(cms).any():
        raise ResultsError("%s: column 'id': not every particle is sampled at every time" % path)
    return times, ids, cms


def mapped_table(name, path, mapping):
    if name not in results.TABLE:
        raise ResultsError("--table %s: unknown table (valid: %s)" % (name, ", ".join(results.TABLE)))
    table = results.TABLE[name]
    pairs = {}
    for item in filter(None, mapping.split(",")):
        if "=" not in item:
            raise ResultsError("--table %s %s: mapping '%s' is not format=source" % (name, path, item))
        ours, theirs = (x.strip() for x in item.split("=", 1))
        if ours not in table.columns:
            raise ResultsError("--table %s %s: '%s' is not a column of %s (columns %s)" % (
                name, path, ours, table.file, ",".join(table.columns)))
        pairs[ours] = theirs
    source = [pairs.get(c, c) for c in table.columns]
    cols = results.read_table(path, source, integer=[pairs.get(c, c) for c in table.integer])
    return {c: cols[s] for c, s in zip(table.columns, source)}


def manifest_of(a, ids):
    return {"solver": a.solver, "case": a.case, "G": a.G, "u0": a.u0, "u0_over_umf": a.u0_over_umf,
            "particles": a.particles if a.particles is not None else int(len(ids)),
            "coating_start": a.coating_start, "notes": a.notes}


def import_dumps(a):
    steps, ids, cms = samples_from_dumps(a.pattern, a.id, a.cm)
    times = np.round(steps * a.dt + a.time_offset, 12)
    tables = derived_tables(times, ids, cms, a.gap)
    m = manifest_of(a, ids)
    m["source"] = os.path.abspath(a.pattern)
    return m, tables


def import_csv(a):
    given = {}
    for name, path, mapping in a.table:
        given[name] = mapped_table(name, path, mapping)
    if "particles_cm" not in given:
        raise ResultsError("rfb-import csv: --table particles_cm FILE MAPPING is required (the C_m samples)")
    times, ids, cms = samples_from_table(given["particles_cm"], a.table[[t[0] for t in a.table].index("particles_cm")][1])
    tables = derived_tables(times, ids, cms, a.gap)
    tables.update(given)
    return manifest_of(a, ids), tables


def main(argv=None):
    p = argparse.ArgumentParser(prog="rfb-import", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="source", required=True)
    d = sub.add_parser("dumps", help="a LIGGGHTS text-dump series with id and C_m columns")
    d.add_argument("pattern", help="glob of one-snapshot dumps (quote it), or one file of many snapshots")
    d.add_argument("--dt", type=float, required=True, help="DEM time step, s (time = step * dt + offset)")
    d.add_argument("--time-offset", type=float, default=0.0, help="added to step * dt, s")
    d.add_argument("--id", default="id", help="the id column (default id)")
    d.add_argument("--cm", default="f_spray[1]", help="the C_m column (default f_spray[1])")
    c = sub.add_parser("csv", help="plain CSV files with a column mapping")
    c.add_argument("--table", nargs=3, action="append", required=True, metavar=("NAME", "FILE", "MAPPING"))
    for q in (d, c):
        q.add_argument("--out", required=True, help="results folder to write")
        q.add_argument("--solver", default="unknown")
        q.add_argument("--case", default="imported")
        q.add_argument("--G", type=float, default=None)
        q.add_argument("--u0", type=float, default=None)
        q.add_argument("--u0-over-umf", type=float, default=None)
        q.add_argument("--particles", type=int, default=None)
        q.add_argument("--coating-start", type=float, default=0.0, help="spray start on the data's clock, s")
        q.add_argument("--notes", default="")
        q.add_argument("--gap", type=float, default=circulation.DEFAULT_GAP,
                       help="circulation estimator: merge re-entries within this time, s (default 0.01)")
    a = p.parse_args(argv)
    try:
        manifest, tables = (import_dumps if a.source == "dumps" else import_csv)(a)
        results.write(a.out, manifest, **tables)
        back = results.read(a.out)
    except ResultsError as e:
        print("rfb-import: error: %s" % e, file=sys.stderr)
        return 2
    print("rfb-import: %s: %d coating rows, %d C_m samples, %d circulation intervals" % (
        a.out, len(back.coating["time"]), len(back.particles_cm["time"]), len(back.circulation["id"])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
