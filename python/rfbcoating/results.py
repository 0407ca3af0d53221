"""The results format rfb-results/1 (docs/results-format.md): a folder that any solver writes
with a few lines of code and rfb-compare reads.

    from rfbcoating import results
    results.write("run/results", {"solver": "cfdDemFoam", "case": "rfb-reduced", "G": 10.0,
                                  "u0": 4.34, "u0_over_umf": 1.8, "particles": 3529,
                                  "coating_start": 0.3, "notes": ""},
                  coating=[(t, cv, mean_cm, never), ...], particles_cm=[(t, id, cm), ...],
                  circulation=[(id, interval), ...], pressure_drop=[(t, dp), ...])
    r = results.read("run/results")      # r.coating["cv"] is a numpy array

Times are seconds on the run's own clock (any origin); the manifest's coating_start is the
spray start on that clock, so that two runs are compared on the coating time t - coating_start.
"""
import csv
import json
import math
import os

import numpy as np

FORMAT = "rfb-results/1"
MANIFEST = "manifest.json"

# Keys every manifest holds; the numbers may be null where they do not apply (a DEM-only run has
# no gas, hence no u0). More keys are allowed and kept.
MANIFEST_KEYS = ("format", "solver", "case", "G", "u0", "u0_over_umf", "particles", "coating_start", "notes")
_STRING_KEYS = ("solver", "case", "notes")
_NULLABLE_NUMBER_KEYS = ("G", "u0", "u0_over_umf")


class Table:
    """One CSV file of the format: its file name, its columns in order, which of them hold
    integers, whether it must be present and whether its first column is a time series that may
    not run backwards."""

    def __init__(self, name, columns, required, integer=(), ordered=True):
        self.name, self.file, self.columns = name, name + ".csv", tuple(columns)
        self.required, self.integer, self.ordered = required, tuple(integer), ordered


# Required: coating, particles_cm, circulation (each may hold no rows but the header, e.g. no
# circulation completed yet). Optional, a missing file meaning "not compared": pressure_drop
# (a DEM-only run has no gas), radial_profile, bed_height.
TABLES = (
    Table("coating", ("time", "cv", "mean_cm", "never_coated"), required=True),
    Table("particles_cm", ("time", "id", "cm"), required=True, integer=("id",)),
    Table("circulation", ("id", "interval"), required=True, integer=("id",), ordered=False),
    Table("pressure_drop", ("time", "dp"), required=False),
    Table("radial_profile", ("r", "solid_fraction"), required=False),
    Table("bed_height", ("time", "value"), required=False),
)
TABLE = {t.name: t for t in TABLES}


class ResultsError(Exception):
    """A results folder that is not rfb-results/1; the message names the file and the column or
    key, and says what was expected."""


class Results:
    """A read results folder: .folder, .manifest (dict) and one attribute per table, each None
    (file absent) or a dict column name -> numpy array (integers for id, floats otherwise)."""

    def __init__(self, folder, manifest, tables):
        self.folder, self.manifest = folder, manifest
        for t in TABLES:
            setattr(self, t.name, tables.get(t.name))

    def path(self, name):
        return os.path.join(self.folder, TABLE[name].file if name in TABLE else name)


# ---------------------------------------------------------------------------------------- write

def save_figure(fig, path, **options):
    """fig.savefig(path, **options), written whole: into a temporary beside it (the same extension,
    so that matplotlib picks the same format), then renamed. A figure stopped half-way leaves the
    last complete one, never a truncated PNG. The path needs an extension (it names the format)."""
    stem, ext = os.path.splitext(path)
    if not ext:
        raise ValueError(f"save_figure: {path} has no extension (.png, .pdf, ...) to name its format")
    tmp = "%s.tmp.%d%s" % (stem, os.getpid(), ext)
    try:
        fig.savefig(tmp, **options)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def _atomic_write(path, text):
    tmp = "%s.tmp.%d" % (path, os.getpid())
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def _cell(value, integer, where):
    if integer:
        try:
            if float(value) != int(value):
                raise ValueError
            return str(int(value))
        except (TypeError, ValueError, OverflowError):
            raise ResultsError("%s: %r is not an integer" % (where, value)) from None
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ResultsError("%s: %r is not a number" % (where, value)) from None
    if not math.isfinite(x):
        raise ResultsError("%s: %r is not a finite number" % (where, value))
    return repr(x)  # shortest text that reads back to the same double


def _rows(table, data):
    """Rows of a table given as an iterable of tuples in the format's column order, or as a
    mapping column -> sequence."""
    if hasattr(data, "keys"):
        missing = [c for c in table.columns if c not in data]
        if missing:
            raise ResultsError("%s: no column %s in the data given to write()" % (table.file, missing[0]))
        return zip(*[data[c] for c in table.columns])
    return data


def _table_text(table, data):
    lines = [",".join(table.columns)]
    for n, row in enumerate(_rows(table, data)):
        row = tuple(row)
        if len(row) != len(table.columns):
            raise ResultsError("%s: row %d has %d values, the columns are %s" % (
                table.file, n + 1, len(row), ",".join(table.columns)))
        lines.append(",".join(_cell(v, c in table.integer, "%s: row %d, column %s" % (table.file, n + 1, c))
                              for v, c in zip(row, table.columns)))
    return "\n".join(lines) + "\n"


def _check_manifest(manifest, where):
    missing = [k for k in MANIFEST_KEYS if k not in manifest]
    if missing:
        raise ResultsError("%s: no key '%s' (required: %s)" % (where, missing[0], ", ".join(MANIFEST_KEYS)))
    if manifest["format"] != FORMAT:
        raise ResultsError("%s: key 'format' is %r: unknown format (this reader knows %r)" % (
            where, manifest["format"], FORMAT))
    for k in _STRING_KEYS:
        if not isinstance(manifest[k], str):
            raise ResultsError("%s: key '%s' must be a string, got %r" % (where, k, manifest[k]))
    for k in _NULLABLE_NUMBER_KEYS + ("coating_start", "particles"):
        v = manifest[k]
        if v is None and k in _NULLABLE_NUMBER_KEYS:
            continue
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ResultsError("%s: key '%s' must be a number%s, got %r" % (
                where, k, " or null" if k in _NULLABLE_NUMBER_KEYS else "", v))
    if int(manifest["particles"]) != manifest["particles"] or manifest["particles"] < 0:
        raise ResultsError("%s: key 'particles' must be a count, got %r" % (where, manifest["particles"]))


def write(folder, manifest, coating=None, particles_cm=None, circulation=None, pressure_drop=None,
          radial_profile=None, bed_height=None):
    """Write an rfb-results/1 folder (created if needed). manifest: a dict with the keys of
    MANIFEST_KEYS ("format" is filled in; more keys are kept). Each table: an iterable of row
    tuples in the format's column order, or a mapping column -> sequence; None writes no file,
    which is allowed for pressure_drop, radial_profile and bed_height only. Every file is written
    to a temporary name and renamed; the manifest goes last, so a folder with a manifest is
    complete. Optional files of an earlier write that this one lacks are removed."""
    given = {"coating": coating, "particles_cm": particles_cm, "circulation": circulation,
             "pressure_drop": pressure_drop, "radial_profile": radial_profile, "bed_height": bed_height}
    manifest = {"format": FORMAT, **manifest}  # the format first, for a reader of the file
    where = os.path.join(folder, MANIFEST)
    _check_manifest(manifest, where + " (to be written)")
    texts = {}
    for t in TABLES:
        if given[t.name] is None:
            if t.required:
                raise ResultsError("%s: required (columns %s); pass an empty list when there are no rows" % (
                    os.path.join(folder, t.file), ",".join(t.columns)))
            continue
        texts[t.name] = _table_text(t, given[t.name])
    os.makedirs(folder, exist_ok=True)
    if os.path.exists(where):
        os.remove(where)  # a reader meanwhile sees an incomplete folder, not a mixed one
    for t in TABLES:
        path = os.path.join(folder, t.file)
        if t.name in texts:
            _atomic_write(path, texts[t.name])
        elif os.path.exists(path):
            os.remove(path)
    _atomic_write(where, json.dumps(manifest, indent=1, sort_keys=False) + "\n")
    return folder


# ----------------------------------------------------------------------------------------- read

def read_table(path, columns, integer=(), ordered=None):
    """Columns of a CSV file with a header line: a dict name -> numpy array for the named columns
    (they must all be there and hold finite numbers; other columns are kept, as numbers when they
    all parse, else as text). ordered: a column that may not decrease."""
    try:
        with open(path, newline="") as f:
            lines = list(csv.reader(f))
    except OSError as e:
        raise ResultsError("%s: cannot read: %s" % (path, e.strerror)) from None
    except csv.Error as e:
        raise ResultsError("%s: not a CSV file: %s" % (path, e)) from None
    if not lines or not any(h.strip() for h in lines[0]):
        raise ResultsError("%s: no header line (expected %s)" % (path, ",".join(columns)))
    header = [h.strip() for h in lines[0]]
    if len(set(header)) != len(header) or "" in header:
        raise ResultsError("%s: bad header %r: empty or repeated column names (expected %s)" % (
            path, ",".join(header), ",".join(columns)))
    for c in columns:
        if c not in header:
            raise ResultsError("%s: no column '%s' in the header %r (expected %s)" % (
                path, c, ",".join(header), ",".join(columns)))
    values = {h: [] for h in header}
    for n, row in enumerate(lines[1:], start=2):
        if not row or (len(row) == 1 and not row[0].strip()):
            continue
        if len(row) != len(header):
            raise ResultsError("%s: line %d has %d values for the %d columns %s" % (
                path, n, len(row), len(header), ",".join(header)))
        for h, v in zip(header, row):
            values[h].append(v)
    out = {}
    for h in header:
        if h not in columns:  # a column of its own: numbers when it holds numbers, else text
            out[h] = np.array(values[h], dtype=float) if all(_parses(float, v) for v in values[h]) else np.array(values[h])
            continue
        kind = int if h in integer else float
        try:
            array = np.array([kind(v) for v in values[h]], dtype=kind)
        except ValueError:
            bad = next(k for k, v in enumerate(values[h]) if not _parses(kind, v))
            raise ResultsError("%s: column '%s', value %r is not %s" % (
                path, h, values[h][bad], "an integer" if kind is int else "a number")) from None
        if kind is float and not np.all(np.isfinite(array)):
            bad = int(np.nonzero(~np.isfinite(array))[0][0])
            raise ResultsError("%s: column '%s', value %r is not a finite number" % (path, h, values[h][bad]))
        out[h] = array
    if ordered and len(out[ordered]) > 1 and np.any(np.diff(out[ordered]) < 0):
        k = int(np.nonzero(np.diff(out[ordered]) < 0)[0][0])
        raise ResultsError("%s: column '%s' runs backwards (%r after %r)" % (
            path, ordered, out[ordered][k + 1], out[ordered][k]))
    return out


def _parses(kind, v):
    try:
        kind(v)
        return True
    except ValueError:
        return False


def read_manifest(folder):
    where = os.path.join(folder, MANIFEST)
    if not os.path.isdir(folder):
        raise ResultsError("%s: no such results folder" % folder)
    if not os.path.exists(where):
        raise ResultsError("%s: missing (an rfb-results/1 folder has a manifest, written last)" % where)
    try:
        with open(where) as f:
            manifest = json.load(f)
    except ValueError as e:
        raise ResultsError("%s: not JSON: %s" % (where, e)) from None
    if not isinstance(manifest, dict):
        raise ResultsError("%s: not a JSON object" % where)
    if "format" not in manifest:
        raise ResultsError("%s: no key 'format' (expected %r)" % (where, FORMAT))
    _check_manifest(manifest, where)
    return manifest


def read(folder):
    """Read and check an rfb-results/1 folder; ResultsError names the file and column or key."""
    manifest = read_manifest(folder)
    tables = {}
    for t in TABLES:
        path = os.path.join(folder, t.file)
        if not os.path.exists(path):
            if t.required:
                raise ResultsError("%s: missing (required, columns %s)" % (path, ",".join(t.columns)))
            continue
        tables[t.name] = read_table(path, t.columns, t.integer,
                                    "time" if t.ordered and "time" in t.columns else None)
    return Results(folder, manifest, tables)
