"""Readers of OpenFOAM output without OpenFOAM: the internalField of a volScalarField or
volVectorField (ascii or binary; the RFB cases write binary), the pressure drop that cfdDemFoam
writes to postProcessing/pressureDrop.dat, and numbers of a run's constant/couplingProperties."""
import os
import re
import struct

import numpy as np

from .results import ResultsError


def read_field(path, cells=None):
    """Values of the internalField of the field file at path (a list of floats or of 3-tuples);
    a uniform field needs cells."""
    data = open(path, "rb").read()
    binary = re.search(rb"format\s+binary", data[:3000]) is not None
    body = data[data.index(b"internalField"):]
    uniform = re.match(rb"internalField\s+uniform\s+(\(([^)]*)\)|[-+0-9.eE]+)\s*;", body)
    if uniform:
        if cells is None:
            raise ResultsError("%s: uniform internalField, number of cells unknown" % path)
        value = [float(v) for v in uniform.group(2).split()] if uniform.group(2) else float(uniform.group(1))
        return [tuple(value) if isinstance(value, list) else value] * cells
    m = re.match(rb"internalField\s+nonuniform\s+List<(scalar|vector)>\s*(\d+)\s*\(", body)
    if not m:
        raise ResultsError("%s: cannot parse the internalField" % path)
    width, count = (1 if m.group(1) == b"scalar" else 3), int(m.group(2))
    start = m.end()
    if binary:
        values = struct.unpack("<%dd" % (width * count), body[start:start + 8 * width * count])
    else:
        values = [float(v) for v in re.findall(rb"[-+0-9.eE]+", body[start:body.index(b";", start)])[:width * count]]
    if len(values) != width * count:
        raise ResultsError("%s: %d values for %d cells" % (path, len(values), count))
    return [tuple(values[k * width:(k + 1) * width]) for k in range(count)] if width == 3 else list(values)


def read_pressure_drop(path):
    """(time, dp) numpy arrays of cfdDemFoam's postProcessing/pressureDrop.dat: lines
    'time pressureDrop' (s, Pa, inlet - outlet), '#' comments."""
    t, dp = [], []
    try:
        lines = open(path).read().split("\n")
    except OSError as e:
        raise ResultsError("%s: cannot read: %s" % (path, e.strerror)) from None
    for n, line in enumerate(lines, start=1):
        words = line.split()
        if not words or words[0].startswith("#"):
            continue
        try:
            t.append(float(words[0]))
            dp.append(float(words[1]))
        except (ValueError, IndexError):
            raise ResultsError("%s: line %d: expected 'time pressureDrop', got %r" % (path, n, line)) from None
    return np.array(t), np.array(dp)


def coupling_entries(run):
    """(name, number) of every line of a run's constant/couplingProperties whose second word is a
    number, in file order; other lines (vector entries, dictionaries, comments) are passed over."""
    for line in open(os.path.join(run, "constant", "couplingProperties")):
        words = line.split("//")[0].replace(";", " ").split()
        if len(words) > 1:
            try:
                yield words[0], float(words[1])
            except ValueError:
                continue


def coupling_value(run, key):
    """A number of a run's constant/couplingProperties (the first numeric entry of that name),
    or None."""
    return next((value for name, value in coupling_entries(run) if name == key), None)
