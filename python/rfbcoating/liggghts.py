"""Readers of LIGGGHTS text dumps (`dump custom ... *.txt`): one snapshot, a series of
snapshot files, and the multi-snapshot dump of the tracked particles (tracked.txt)."""
import glob
import os
import re
import sys

import numpy as np

from .results import ResultsError


class DumpError(ResultsError):
    """A dump that cannot be read; the message names the file and what is wrong."""


def read_dump(path):
    """Columns of a LIGGGHTS text dump (one snapshot) as a dict of arrays."""
    try:
        with open(path) as f:
            lines = f.readlines()
    except OSError as e:
        raise DumpError("%s: cannot read: %s" % (path, e.strerror)) from None
    for i, line in enumerate(lines):
        if line.startswith("ITEM: ATOMS"):
            names = line.split()[2:]
            try:
                data = np.loadtxt(lines[i + 1:], ndmin=2)
            except ValueError as e:
                raise DumpError("%s: bad ITEM: ATOMS rows: %s" % (path, e)) from None
            if data.size and data.shape[1] != len(names):
                raise DumpError("%s: %d values per row for the %d columns %s" % (
                    path, data.shape[1], len(names), " ".join(names)))
            if not data.size:
                data = np.zeros((0, len(names)))
            return {n: data[:, k] for k, n in enumerate(names)}
    raise DumpError("%s: no ITEM: ATOMS section" % path)


def dump_step(path):
    """The time step of a one-snapshot dump (the line after ITEM: TIMESTEP)."""
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: TIMESTEP"):
                return int(next(f))
    raise DumpError("%s: no ITEM: TIMESTEP" % path)


def dump_series(pattern):
    """[(step, path)] of the files matching a glob pattern (e.g. VTK-particles/particles_*.txt),
    ordered by the step number in the name (the last integer of it)."""
    out = []
    for path in glob.glob(pattern):
        m = re.findall(r"(\d+)", os.path.basename(path))
        if m:
            out.append((int(m[-1]), path))
    return sorted(out)


def read_tracked(path, dt):
    """Times (s, from the first sample), C_m (samples x particles, columns in id order) and the
    ids of a LIGGGHTS text dump of many snapshots with columns id and C_m (the first other
    column). A snapshot cut by a run that stopped ends the series; a snapshot holding another
    particle set than the first raises DumpError."""
    steps, rows, ids = read_snapshots(path)
    return (np.array(steps) - steps[0]) * dt, np.array(rows), ids


def read_snapshots(path, cm_column=None, minimum=2):
    """(steps, C_m rows, ids) of a multi-snapshot dump with an id column; cm_column defaults to
    the first column that is not id. Fewer than `minimum` complete snapshots raise DumpError (a
    time series needs two; a run shorter than two samples may ask for fewer and get ids None
    when there is none)."""
    steps, rows, ids = [], [], None
    try:
        with open(path) as f:
            lines = f.read().split("\n")
    except OSError as e:
        raise DumpError("%s: cannot read: %s" % (path, e.strerror)) from None
    k = 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            if k + 9 > len(lines):
                break  # a header cut by a run that stopped: keep the complete snapshots
            step = int(lines[k + 1])
            count = int(lines[k + 3])
            header = lines[k + 8].split()[2:]
            if "id" not in header:
                raise DumpError("%s: snapshot at step %d has no column 'id' (columns %s)" % (path, step, " ".join(header)))
            column = cm_column or [c for c in header if c != "id"][0]
            if column not in header:
                raise DumpError("%s: snapshot at step %d has no column '%s' (columns %s)" % (
                    path, step, column, " ".join(header)))
            block = lines[k + 9:k + 9 + count]
            try:
                data = np.array([[float(x) for x in line.split()] for line in block], ndmin=2)
                complete = len(block) == count and data.shape[1] == len(header)
            except ValueError:
                complete = False
            if not complete:  # cut by a run that stopped: keep the complete snapshots before it
                print("%s: snapshot at step %d is incomplete; %d complete snapshots kept" % (path, step, len(steps)),
                      file=sys.stderr)
                break
            order = np.argsort(data[:, header.index("id")])
            these = data[order, header.index("id")].astype(int)
            if ids is None:
                ids = these
            elif not np.array_equal(ids, these):
                raise DumpError("%s: snapshot at step %d holds other particles than the first" % (path, step))
            steps.append(step)
            rows.append(data[order, header.index(column)])
            k += 9 + count
        else:
            k += 1
    if len(steps) < minimum:
        raise DumpError("%s: fewer than %s complete snapshots" % (path, "two" if minimum == 2 else minimum))
    return steps, rows, ids


def loop_times(log):
    """[(seconds, procs, steps, atoms)] from the 'Loop time of' lines of a LIGGGHTS log."""
    out = []
    if not os.path.exists(log):
        return out
    pat = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
    with open(log) as f:
        for line in f:
            m = pat.search(line)
            if m:
                out.append((float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))))
    return out
