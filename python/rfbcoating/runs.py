"""What the case drivers leave in a run folder: run_info.txt (key=value lines), the CSV of the
LIGGGHTS fix spray/coating (liggghts-plugin/doc/fix_spray_coating.txt, `file` keyword) and the
numbers of constant/couplingProperties."""
import os
import sys

from .openfoam import coupling_entries, coupling_value  # noqa: F401  (numbers of constant/couplingProperties)
from .results import read_table

REPOSITORY = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def build_bin():
    """The folder of the executables to run: $RFB_BIN when set (ctest sets it to its own build's
    bin/), else the bin/ of the build that scripts/setup.sh [DIR] made last (.rfb-build-dir in the
    repository; the drivers' cases/common/build_dir.sh reads the same). Exits with a message
    when there is neither."""
    if os.environ.get("RFB_BIN"):
        return os.environ["RFB_BIN"]
    marker = os.path.join(REPOSITORY, ".rfb-build-dir")
    if os.path.exists(marker):
        return os.path.join(open(marker).read().strip(), "bin")
    sys.exit(f"no build to run: run scripts/setup.sh [DIR] first (it records DIR in {marker}), or set RFB_BIN=DIR/bin")


# The columns of the fix spray/coating CSV that the results use (and the stock fallback of
# cases/rfb-dem writes too).
FIX_COATING_COLUMNS = ("step", "time", "meanCoating", "stdCoating", "Cv", "uncoatedFraction")


def read_run_info(run):
    """The key=value lines of RUN/run_info.txt as a dict of strings ({} when absent)."""
    info = {}
    path = os.path.join(run, "run_info.txt")
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                if "=" in line:
                    k, v = line.rstrip("\n").split("=", 1)
                    info[k.strip()] = v.strip()
    return info


def read_fix_coating(path):
    """Columns of a fix spray/coating CSV (numpy arrays by header name), None when the file is
    absent or holds no row; ResultsError on a missing column or a bad value."""
    if not os.path.exists(path):
        return None
    cols = read_table(path, FIX_COATING_COLUMNS)
    return cols if len(cols["time"]) else None


# The numbers of a coupled run's couplingProperties that its plots use: None = required,
# else the default when the driver did not write it.
COUPLED_CASE_NUMBERS = {"superficialVelocity": None, "vesselOmega": None, "depth": None, "filterRadius": None,
                        "demTimeStep": None, "coatStart": 0.0, "sprayOn": 0.0, "clockOrigin": 0.0}


def read_coupled_case(run):
    """COUPLED_CASE_NUMBERS of RUN/constant/couplingProperties (written by the coupled drivers) as
    a dict of floats, the last numeric entry of each name; exits naming the file and the missing
    names when a required one is absent."""
    numbers = dict(COUPLED_CASE_NUMBERS)
    for name, value in coupling_entries(run):
        if name in numbers:
            numbers[name] = value
    missing = [k for k, value in numbers.items() if value is None]
    if missing:
        sys.exit(f"{run}/constant/couplingProperties: no {', '.join(missing)}")
    return numbers
