# Shared by the case drivers (cases/common/run_rfb_coupled.sh, run_fb_coupled.sh,
# cases/rfb-dem/Allrun); source it, do not run it. Sets ROOT (the project), BIN (its
# executables: $RFB_BIN when set, as ctest sets it to its own build's bin/, else build/bin), PYTHON (Debian's, which has numpy and matplotlib; override with PYTHON=...),
# MPIEXEC (the MPI launcher: $RFB_MPIEXEC when set, as ctest sets it to the build's, else mpirun),
# WM_PROJECT_DIR for Debian's OpenFOAM tools, PYTHONPATH to this tree's python/ (the rfbcoating
# package, whatever an installed rfbcoating.pth points at), the option checks every driver uses, and the
# run helpers (mpi_launch, run_logged, check_ranks, run_cfd_dem_foam).
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$(dirname "${BASH_SOURCE[0]}")/build_dir.sh"  # BIN: $RFB_BIN, else the last scripts/setup.sh build
PYTHON="${PYTHON:-/usr/bin/python3}"
MPIEXEC="${RFB_MPIEXEC:-mpirun}"
export WM_PROJECT_DIR=/usr/share/openfoam
export PYTHONPATH="$ROOT/python${PYTHONPATH:+:$PYTHONPATH}"

die() { echo "Allrun: error: $*" >&2; exit 2; }
need() { [[ $# -ge 2 && -n "$2" ]] || die "option $1 needs a value"; }
number() {  # number NAME VALUE: a plain non-negative decimal (1, 1.5, .5, 1e-3)
    [[ "$2" =~ ^[0-9]+([.][0-9]*)?([eE][-+]?[0-9]+)?$|^[.][0-9]+([eE][-+]?[0-9]+)?$ ]] ||
        die "$1 expects a non-negative number, got '$2'"
}
positive() { number "$1" "$2"; awk -v v="$2" 'BEGIN { exit !(v > 0) }' || die "$1 must be > 0, got '$2'"; }
integer() { [[ "$2" =~ ^[1-9][0-9]*$ ]] || die "$1 expects a positive integer, got '$2'"; }

# The DEM numerics options of both coupled drivers: dem_numerics_usage prints their help,
# dem_numerics_option OPTION VALUE takes one, dem_numerics_finish (after the parse) checks them
# and sets dt (s), kn (N/m), skinOverride (m, 0: the case's own skin) and guardsWarnOnly (0|1) for
# the case files.
demDt="" kn="" skin="" guards=stop
dem_numerics_usage() {
    cat <<USAGE
  --dem-dt DT        DEM time step in s (default: the paper's 1.5e-5, cases/common/paper_dem.in)
  --kn K             normal spring stiffness in N/m at the same restitution (default: the paper's
                     5000); the bed the run starts from was settled with the paper's
  --skin S           neighbour skin in m (default: the case's own, 0.5 mm; 1 mm in the RFB's lab
                     frame): numerics only, the lists are rebuilt before a pair can touch unseen
                     (docs/work-precision.md#in-the-coupled-bed-the-neighbour-builds)
  --guards stop|warn fix stability/guard (time step against T_d, overlaps): stop a run past its
                     limits (default), or only warn (validation/stability_map.py maps what happens)
USAGE
}
dem_numerics_option() {
    case "$1" in
        --dem-dt) demDt="$2" ;;
        --kn) kn="$2" ;;
        --skin) skin="$2" ;;
        --guards) guards="$2" ;;
    esac
}
dem_numerics_finish() {
    [[ -n "$demDt" ]] && positive --dem-dt "$demDt"
    [[ -n "$kn" ]] && positive --kn "$kn"
    [[ -n "$skin" ]] && positive --skin "$skin"
    skinOverride="${skin:-0}"
    [[ "$guards" == stop || "$guards" == warn ]] || die "--guards must be stop or warn, got '$guards'"
    dt=$("$PYTHON" -c "from rfbcoating import params as p; print(repr(p.read()['dt']))")
    [[ -n "$demDt" ]] && dt="$demDt"
    [[ -n "$kn" ]] || kn=$("$PYTHON" -c "from rfbcoating import params as p; print(repr(p.read()['kn']))")
    guardsWarnOnly=0; [[ "$guards" == warn ]] && guardsWarnOnly=1
    return 0
}

# --preset fast|paper|accurate: the numerics of the work-precision study (validation/work_precision.py,
# its result validation/results/work_precision/work_precision.json, docs/work-precision.md).
# preset_defaults ARGS... (call it after the driver's defaults, before its option parse) sets the
# defaults of kn, demDt, steps, radialCells, voidage and smoothing from the preset named in ARGS, so that
# an option given on the command line still wins; preset_report FILE appends to FILE (summary.txt)
# what the study measured for the preset.
preset=paper
PRESETS_USAGE="  --preset fast|paper|accurate  numerics from the work-precision study (default paper; docs/work-precision.md):
                     paper: Table 2 (DEM step 1.5e-5 s, 10 DEM steps per CFD step, 12 radial cells,
                       centre voidage); fast: softer springs k_n 500 N/m at the same restitution,
                       DEM step 4.74e-5 s (the paper's dt / T_d), 3 DEM steps per CFD step;
                       accurate: DEM step 7.5e-6 s, 5 steps per CFD step, 24 radial cells, divided
                       voidage smoothed over 2 mm; explicit options override the preset's"
preset_defaults() {
    local prev="" arg
    for arg in "$@"; do [[ "$prev" == --preset ]] && preset="$arg"; prev="$arg"; done
    case "$preset" in
        paper) ;;
        fast) kn=500 demDt=4.74e-05 steps=3 ;;
        accurate) demDt=7.5e-06 steps=5 radialCells=24 voidage=divided smoothing=0.002 ;;
        *) die "--preset must be fast, paper or accurate, got '$preset'" ;;
    esac
}
preset_report() {
    "$PYTHON" - "$ROOT/validation/results/work_precision/work_precision.json" "$preset" >> "$1" <<'PY' || true
import json, sys
study = json.load(open(sys.argv[1]))
p, floor = study["presets"][sys.argv[2]], study["noise_floor"]
line = f"preset {sys.argv[2]} ({study['presets']['rule_fast'] if sys.argv[2] == 'fast' else 'see docs/work-precision.md'}): "
line += f"measured on the reduced RFB at 10 G, 1.8 u_mf ({sys.argv[1].split('/validation/')[-1]}, {study['date']}): "
line += f"{p['speedup_vs_paper']:.2f}x the paper's speed"
if isinstance(p["errors"], dict):
    line += "; error against the reference: " + ", ".join(
        f"{k} {100 * v:.1f} % (noise floor {100 * floor[k]:.1f} %)" for k, v in p["errors"].items())
else:
    line += "; it is the reference"
print(line)
PY
}

mpi_launch() {  # mpi_launch N: sets the array launch to the command prefix that starts N MPI ranks
    command -v "$MPIEXEC" >/dev/null ||
        die "--np $1 needs the MPI launcher '$MPIEXEC' (apt-get install openmpi-bin, or set RFB_MPIEXEC)"
    launch=("$MPIEXEC" -n "$1")
    local version
    version=$("$MPIEXEC" --version 2>&1) || true
    if [[ "$version" == *"Open MPI"* || "$version" == *OpenRTE* ]]; then  # its own flags (docs/dependencies.md#runtime-quirks)
        if [[ "$(id -u)" == 0 ]]; then launch+=(--allow-run-as-root); fi
        if [[ "$1" -gt "$(nproc)" ]]; then launch+=(--oversubscribe); fi
    fi
}

run_logged() {  # run_logged [--all] NAME LOG COMMAND...: runs COMMAND, its output into LOG and on the
    # screen (only its progress and error lines unless --all); when COMMAND fails, exits with
    # COMMAND's own status and a message naming NAME, the status and LOG
    local all=0
    if [[ "$1" == --all ]]; then all=1; shift; fi
    local name="$1" log="$2" statuses=()
    shift 2
    if [[ "$all" == 1 ]]; then
        { "$@" 2>&1 | tee "$log"; statuses=("${PIPESTATUS[@]}"); } || true
    else
        { "$@" 2>&1 | tee "$log" | { grep --line-buffered -E "^progress:|FOAM FATAL|ERROR" || true; }
          statuses=("${PIPESTATUS[@]}"); } || true
    fi
    if [[ "${statuses[0]}" != 0 ]]; then
        echo "Allrun: error: $name failed with exit status ${statuses[0]}: see $log" >&2
        exit "${statuses[0]}"
    fi
    [[ "${statuses[1]}" == 0 ]] || die "could not write $log (tee exit status ${statuses[1]})"
}

run_cfd_dem_foam() {  # run_cfd_dem_foam DIR N [resume]: cfdDemFoam on the case DIR, serial or on N ranks
    # (decomposed before unless resumed, reconstructed after; the launcher of mpi_launch N, in the
    # array launch), its log DIR/log.cfdDemFoam; stops on a failure, a run without End, or other rank counts
    local runDir="$1" np="$2" mode="${3:-}"
    if [[ "$np" -gt 1 && "$mode" != resume ]]; then
        decomposePar -case "$runDir" > "$runDir/log.decomposePar" 2>&1 || die "decomposePar failed: see $runDir/log.decomposePar"
    fi
    if [[ "$np" -gt 1 ]]; then
        run_logged cfdDemFoam "$runDir/log.cfdDemFoam" "${launch[@]}" "$BIN/cfdDemFoam" -case "$runDir" -parallel
    else
        run_logged cfdDemFoam "$runDir/log.cfdDemFoam" "$BIN/cfdDemFoam" -case "$runDir"
    fi
    grep -q "^End" "$runDir/log.cfdDemFoam" || die "cfdDemFoam exited 0 but did not finish (no End): see $runDir/log.cfdDemFoam"
    check_ranks "$runDir/log.cfdDemFoam" "$np"
    if [[ -f "$runDir/screen.liggghts" ]]; then check_ranks "$runDir/screen.liggghts" "$np"; fi
    if [[ "$np" -gt 1 ]]; then
        reconstructPar -case "$runDir" > "$runDir/log.reconstructPar" 2>&1 || die "reconstructPar failed: see $runDir/log.reconstructPar"
    fi
}

check_ranks() {  # check_ranks LOG N: dies unless LOG says that its run used N MPI ranks
    # (OpenFOAM's header "nProcs : N", LIGGGHTS' "A by B by C MPI processor grid")
    local counts
    counts=$(awk '/^nProcs *: *[0-9]+ *$/ { print $3 }
                  /^ *[0-9]+ by [0-9]+ by [0-9]+ MPI processor grid/ { print $1 * $3 * $5 }' "$1" | sort -u | tr '\n' ' ')
    [[ -n "$counts" ]] || die "$1 states no MPI rank count: cannot tell whether the run used $2 ranks"
    [[ "$counts" == "$2 " ]] || die "asked for $2 MPI ranks, but $1 says the run used ${counts% }"
}

resume_check() {  # resume_check RUNDIR: --resume needs a run folder with a complete checkpoint;
    # checked right after the options, before anything runs or is written
    [[ -d "$1" ]] || die "--resume: no run folder $1 (give the --run-dir of the run to continue)"
    local why
    why=$("$PYTHON" -m rfbcoating.checkpoint latest "$1" 2>&1 >/dev/null) || die "--resume: ${why#checkpoint: error: }"
}

resume_run() {  # resume_run RUNDIR FILE...: --resume of a coupled driver. The case files these
    # options give (the driver's make_case, into a scratch folder) must equal the FILEs the run in
    # RUNDIR was started with (else the run would continue with other physics); the run is then
    # taken back to its last complete checkpoint (rfbcoating.checkpoint: later time folders, dump
    # samples and end-of-run files go, the logs are kept as *.until-<T>), and the new controlDict
    # (the new --end), started at that time, replaces the run's. Sets resumeTime.
    local run="$1" f
    shift
    [[ -d "$run/system" ]] || die "--resume: $run holds no run (no system/ folder): start it without --resume"
    stage="$(mktemp -d)"
    trap 'rm -rf "$stage"' EXIT
    make_case "$stage"
    for f in "$@"; do
        cmp -s "$stage/$f" "$run/$f" || die "--resume: $run was started with other options or an older case template:" \
            "its $f differs from what these options give ($(diff "$run/$f" "$stage/$f" 2>&1 | grep '^[<>]' | head -2 | tr '\n' ' '));" \
            "resume with the options it was started with, or start it again without --resume"
    done
    resumeTime=$("$PYTHON" -m rfbcoating.checkpoint latest "$run") || exit 2
    "$PYTHON" -m rfbcoating.checkpoint prepare "$run" | sed 's/^checkpoint:/Allrun:/' || exit 2
    sed "s|^startTime .*|startTime       $resumeTime;|" "$stage/system/controlDict" > "$run/system/controlDict.tmp" &&
        mv "$run/system/controlDict.tmp" "$run/system/controlDict" || die "cannot write $run/system/controlDict"
    rm -rf "$stage"
}
