"""What the case drivers leave in a run folder: run_info.txt (key=value lines), the CSV of the
LIGGGHTS fix spray/coating (liggghts-plugin/doc/fix_spray_coating.txt, `file` keyword) and the
numbers of constant/couplingProperties."""
import os

from .openfoam import coupling_value  # noqa: F401  (numbers of constant/couplingProperties)
from .results import read_table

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
