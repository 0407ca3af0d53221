"""rfbcoating: the shared Python of the RFB film-coating project.

Modules (import them by name: `from rfbcoating import results`):
  results     the results format rfb-results/1 (docs/results-format.md): write() and read()
  coating     coating statistics of per-particle C_m samples (paper eq. 19)
  circulation the paper's circulation-time estimator (docs/design.md#circulation-time)
  liggghts    readers of LIGGGHTS text dumps (one snapshot, a series, the tracked particles)
  openfoam    readers of OpenFOAM output (internalField, postProcessing/pressureDrop.dat,
              numbers of constant/couplingProperties)
  params      the paper's DEM parameters of cases/common/paper_dem.in
  runs        what the drivers leave in a run folder (run_info.txt, the fix's coating CSV,
              the coupled case's numbers)
  bed         radial solid-fraction profile and inner bed radius of a particle snapshot
  bed_load    the pressure drop a fluidized RFB bed needs as its particles turn
  lattice     the ordered initial beds' lattice: layers along y, closest centres, options
  mpi         the build's MPI launcher and the check of the ranks a run used
  testing     the checks' small solver cases: a logged command, the gas-only annulus case
  compare     rfb-compare: two result folders side by side (python3 -m rfbcoating.compare)
  importers   rfb-import: a LIGGGHTS dump series or a plain CSV into rfb-results/1

Found without sys.path edits: scripts/setup.sh writes <repo>/python into rfbcoating.pth in
/usr/bin/python3's site directory, and ctest and the case drivers set PYTHONPATH=<repo>/python.
A script of another checkout that imports this package stops with a message (_one_checkout).
"""
import os as _os
import sys as _sys


def _checkout_of(path):
    """The folder above `path` that holds python/rfbcoating (a checkout of this project), or None."""
    folder = _os.path.dirname(_os.path.realpath(path))
    while True:
        if _os.path.isfile(_os.path.join(folder, "python", "rfbcoating", "__init__.py")):
            return folder
        parent = _os.path.dirname(folder)
        if parent == folder:
            return None
        folder = parent


def _one_checkout():
    """Stop a script of one checkout that imports this package from another. Why: the package
    finds the spun-up beds, the build and the cached u_mf of its own checkout, so such a script
    would make its runs from another checkout's beds and binaries and name them as its own (seen
    on 2026-12-25: a second clone's scripts/setup.sh had pointed rfbcoating.pth at itself, and a
    study re-made two of its runs from that clone's beds). A script outside any checkout, or
    python -c, is not checked."""
    script = _sys.argv[0] if _sys.argv else ""
    if not script or not _os.path.isfile(script):
        return
    theirs, mine = _checkout_of(script), _checkout_of(__file__)
    if theirs and mine and theirs != mine:
        raise SystemExit(f"{script}: this script belongs to the checkout {theirs}, but rfbcoating is imported from "
                         f"{mine} (rfbcoating.pth, written by scripts/setup.sh of the last checkout set up, or "
                         f"PYTHONPATH): run {theirs}/scripts/setup.sh, or set PYTHONPATH={theirs}/python")


_one_checkout()

