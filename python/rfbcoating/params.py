"""The paper's DEM parameters from cases/common/paper_dem.in (the one source of truth).

Only the base lines of the form `variable NAME equal EXPR` whose EXPR is plain arithmetic are
read; derived lines (those using ${...}) are recomputed here with the same formulas.
"""
import math
import os
import re

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
PAPER_DEM = os.path.normpath(os.path.join(ROOT, "cases", "common", "paper_dem.in"))

_LINE = re.compile(r"^\s*variable\s+(\w+)\s+equal\s+([^#]+?)\s*(#.*)?$")
_ARITHMETIC = re.compile(r"^[0-9.eE+\-*/() ]+$")


def read(path=PAPER_DEM):
    """Dictionary of the base values, plus derived ones (mp, kt, gammaPP, gammaPW, Td)."""
    values = {}
    with open(path) as f:
        for line in f:
            m = _LINE.match(line)
            if not m:
                continue
            name, expr = m.group(1), m.group(2)
            if _ARITHMETIC.match(expr):
                values[name] = float(eval(expr, {"__builtins__": {}}, {}))
    required = ["R", "depth0", "N0", "d", "rho", "kn", "ktRatio", "e", "muPP", "muPW", "muPC", "dt", "g0"]
    missing = [k for k in required if k not in values]
    if missing:
        raise RuntimeError("%s: missing base values %s" % (path, ", ".join(missing)))
    v = values
    v["kt"] = v["kn"] * v["ktRatio"]
    v["mp"] = v["rho"] * math.pi * v["d"] ** 3 / 6.0
    v["Td"] = 2.0 * math.pi * math.sqrt(v["mp"] / v["kn"])
    ln_e = math.log(v["e"])
    factor = -2.0 * ln_e / math.sqrt(math.pi ** 2 + ln_e ** 2)
    v["gammaPP"] = factor * math.sqrt(0.5 * v["mp"] * v["kn"])
    v["gammaPW"] = factor * math.sqrt(v["mp"] * v["kn"])
    return v


def omega_for_G(G, params=None):
    """Vessel rate for G times gravity at the wall: G g = omega^2 R."""
    p = params or read()
    return math.sqrt(G * p["g0"] / p["R"])


if __name__ == "__main__":  # python3 -m rfbcoating.params: print them
    for key, value in sorted(read().items()):
        print("%-10s %.10g" % (key, value))
