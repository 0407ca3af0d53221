"""What the case drivers leave in a run folder: run_info.txt (key=value lines), the CSV of the
LIGGGHTS fix spray/coating (liggghts-plugin/doc/fix_spray_coating.txt, `file` keyword) and the
numbers of constant/couplingProperties."""
import os
import sys

from .openfoam import coupling_entries, coupling_value  # noqa: F401  (numbers of constant/couplingProperties)
from .results import read_table

REPOSITORY = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

# What the coupled cases compute, bumped when a change of the solver or the cases changes it: the
# validation scripts that reuse complete runs (validation/paper/, work_precision.py, cv_prediction.py)
# stamp their runs with it and make an older run again, and their results record it.
RUN_VERSION = "issue7-5"  # 5: u_mf(ramp) the mean over the ramps of 3 beds, the bag filter as fix wall/gran/turning (2026-12-24); 4: harmonic face conductance of the pressure equation, the gas force held in the axial basis (2026-12-20)
# What changed for the divided voidage only (the centre method puts each whole particle in the cell
# of its centre, which the solver remaps into the box: its runs are unchanged):
# 2: its parts across a periodic face wrap to the other side; before, they fell outside the mesh
# and a slice lost 6 % of its solid volume (2026-12-22, docs/verification-coupling.md).
DIVIDED_VOIDAGE_VERSION = "divided-2"


def run_version(options):
    """The version a run with these driver options is stamped with: RUN_VERSION, and the divided
    voidage's own when the options choose it (so that a fix of one method remakes only its runs)."""
    divided = any(a == "--voidage" and b == "divided" for a, b in zip(options, options[1:]))
    return RUN_VERSION + ("+" + DIVIDED_VOIDAGE_VERSION if divided else "")


def umf_cache_is_current(path, voidage):
    """Whether the u_mf cache entry `path` (the umf_ramp.json of validation/rfb_umf_ramp.py) can be
    used by a coupled driver with this voidage method: it reads, holds a finite umf_ramp, and was
    measured by this solver version (its run_version, run_version(["--voidage", voidage])). Anything
    else is measured again by the driver (cases/common/run_rfb_coupled.sh), as a missing entry is:
    a cache that outlives the solver that made it gives runs a u_mf of another model."""
    import json
    import math
    try:
        with open(path) as f:
            entry = json.load(f)
    except (OSError, ValueError):
        return False
    if not isinstance(entry, dict):
        return False
    # a number, as the driver's reader takes it (not a string, not a boolean)
    umf = entry.get("umf_ramp")
    if isinstance(umf, bool) or not isinstance(umf, (int, float)) or not math.isfinite(umf):
        return False
    return entry.get("run_version") == run_version(["--voidage", voidage])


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


def dem_clock(run, dt):
    """A function step -> DEM time (s) for the dumps of a coupled run: LIGGGHTS' own clock. Its
    time is not step x dt when the DEM step changed since step 0: the coupled run continues the
    spun-up bed's step count, made at the paper's DEM step, with its own (--dem-dt, --kn and the
    fast and accurate presets set another). Anchored on the first row of the run's
    postProcessing/coating.csv (fix spray/coating writes LIGGGHTS' step and time): time = t_0 +
    (step - step_0) dt. Without that file or row, on the first particle dump, at the coupled run's
    start, whose time is couplingProperties' clockOrigin (to within a DEM step); without those,
    step x dt (right when the step never changed)."""
    from .liggghts import dump_series
    cols = read_fix_coating(os.path.join(run, "postProcessing", "coating.csv"))
    if cols is None:
        dumps = [s for s, p in dump_series(os.path.join(run, "VTK-particles", "particles_*.txt"))
                 if "final" not in os.path.basename(p)]
        origin = coupling_value(run, "clockOrigin") if dumps else None
        if origin is not None:
            return lambda step: origin + (step - dumps[0]) * dt
        return lambda step: step * dt
    step0, time0 = int(round(float(cols["step"][0]))), float(cols["time"][0])
    return lambda step: time0 + (step - step0) * dt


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


def git_commit():
    """The repository's short HEAD ('unknown' outside a git checkout): what a result was made with."""
    import subprocess
    try:
        r = subprocess.run(["git", "-C", REPOSITORY, "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
        return r.stdout.strip() or "unknown"
    except OSError:
        return "unknown"


def reduced_bed_folder(G=10, seed=1, quick=False):
    """cases/rfb-dem/run/reduced-rotating[-G<G>][-seed<k>[-quick]]: the spun-up reduced beds in the
    rotating frame (seed 1 at G: the coupled drivers' default bed; seed k > 1: a bed spun up from
    initial velocities of seed k, quick: for 0.5 s instead of 2 s)."""
    name = "reduced-rotating" + ("" if G == 10 else "-G%g" % G)
    if seed != 1:
        name += f"-seed{seed}" + ("-quick" if quick else "")
    return os.path.join(REPOSITORY, "cases", "rfb-dem", "run", name)


def spun_up_bed(seed=1, G=10):
    """The reduced slice's bed spun up at G in the rotating frame for the default 2 s (the one
    cases/rfb-reduced starts from at G; another seed of its initial velocities for seed > 1), made
    by cases/rfb-dem when missing, under the lock beside its folder that the drivers and
    validation/paper take too. Returns its restart file; exits with a message when the spin-up fails."""
    import fcntl
    import subprocess
    folder = reduced_bed_folder(G, seed)
    restart = os.path.join(folder, "bed_spunup.restart")
    os.makedirs(os.path.dirname(folder), exist_ok=True)
    with open(folder + ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not os.path.exists(restart):
            print(f"no spun-up bed at {restart}: running cases/rfb-dem (spin-up only, {G:g} G, seed {seed})", flush=True)
            command = [os.path.join(REPOSITORY, "cases", "rfb-dem", "Allrun"), "--frame", "rotating", "--coat", "0",
                       "--G", "%g" % G, "--run-dir", folder] + ([] if seed == 1 else ["--seed", str(seed)])
            r = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
            if r.returncode != 0 or not os.path.exists(restart):
                sys.exit(f"the spin-up of {folder} failed (exit {r.returncode}): see its log.liggghts")
    return restart


def circulation_times(run):
    """(exact, paper's) circulation time of a coupled run (RFB or FB): the fix's mean over every
    particle and step (the last meanCirculationTime of postProcessing/coating.csv) and the paper's
    estimator on the tracked particles (rfbcoating.circulation.summary, its dict)."""
    from . import circulation
    coating = read_table(os.path.join(run, "postProcessing", "coating.csv"), ("time", "meanCirculationTime"))
    # RFB and FB runs alike: the DEM step is required, the vessel's rate only where it turns
    numbers = dict(coupling_entries(run))
    if "demTimeStep" not in numbers:
        sys.exit(f"{run}/constant/couplingProperties: no demTimeStep")
    times, cms, _ = circulation.read_tracked(os.path.join(run, "VTK-particles", "tracked.txt"), numbers["demTimeStep"])
    omega = numbers.get("vesselOmega")
    period = 2 * 3.141592653589793 / omega if omega else None
    return float(coating["meanCirculationTime"][-1]), circulation.summary(times, cms, period=period)
