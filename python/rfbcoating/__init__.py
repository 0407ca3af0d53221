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
"""
