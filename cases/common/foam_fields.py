"""Read the internalField of an OpenFOAM volScalarField / volVectorField, ascii or binary
(the RFB cases write binary), without OpenFOAM: a list of floats or of 3-tuples."""
import re
import struct


def read_field(path, cells=None):
    """Values of the internalField of the field file at path; a uniform field needs cells."""
    data = open(path, "rb").read()
    binary = re.search(rb"format\s+binary", data[:3000]) is not None
    body = data[data.index(b"internalField"):]
    uniform = re.match(rb"internalField\s+uniform\s+(\(([^)]*)\)|[-+0-9.eE]+)\s*;", body)
    if uniform:
        if cells is None:
            raise RuntimeError("%s: uniform internalField, number of cells unknown" % path)
        value = [float(v) for v in uniform.group(2).split()] if uniform.group(2) else float(uniform.group(1))
        return [tuple(value) if isinstance(value, list) else value] * cells
    m = re.match(rb"internalField\s+nonuniform\s+List<(scalar|vector)>\s*(\d+)\s*\(", body)
    if not m:
        raise RuntimeError("%s: cannot parse the internalField" % path)
    width, count = (1 if m.group(1) == b"scalar" else 3), int(m.group(2))
    start = m.end()
    if binary:
        values = struct.unpack("<%dd" % (width * count), body[start:start + 8 * width * count])
    else:
        values = [float(v) for v in re.findall(rb"[-+0-9.eE]+", body[start:body.index(b";", start)])[:width * count]]
    if len(values) != width * count:
        raise RuntimeError("%s: %d values for %d cells" % (path, len(values), count))
    return [tuple(values[k * width:(k + 1) * width]) for k in range(count)] if width == 3 else list(values)
