#!/bin/bash
# Coupled conventional fluidized bed (FB) driver, used by cases/fb-paper/Allrun: the paper's FB
# comparison (same particles, DEM and CFD settings as the RFB, 1 G, u0 = 1.8 u_mf).
#   1. settle (DEM only, when no --restart is given and no matching settled bed exists): the
#      ordered lattice of cases/fb-paper/make_initial_bed.py falls under gravity
#      (cases/fb-paper/DEM/in.settle) -> bed_settled.restart, run_info.txt (depth, periodic, N,
#      height, settled bed height)
#   2. coupled: copies the template cases/common/fb_cfd into a run folder, fills in
#      couplingProperties, makes the box mesh (fb_mesh.py), runs cfdDemFoam (serial, or -parallel
#      under the MPI launcher $RFB_MPIEXEC, default mpirun), converts to VTK and plots
#      (cases/fb-paper/plot_fb.py).
# A failed step stops the driver with that step's exit status and its log's name.
set -euo pipefail

COMMON="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$COMMON/driver_lib.sh"  # ROOT, BIN, PYTHON, MPIEXEC, WM_PROJECT_DIR; die, need, number, mpi_launch, run_logged, check_ranks
FBDIR="$ROOT/cases/fb-paper"

usage() {
    cat <<USAGE
Usage: Allrun [options]
  --reduced          thin periodic slice in y (--slice-depth, about 3500 particles), a few minutes
  --full             the paper's box: 30000 particles, depth 0.051 m, covers (default)
  --umf-multiple M   superficial gas velocity u0 = M u_mf(1 G) (default 1.8, the paper's)
  --end T            coupled simulated time in s (default: reduced 2.0, full 5.0)
  --np N             MPI ranks for the settle and the coupled run (default 1; the launcher is
                     \$RFB_MPIEXEC, default mpirun)
  --model A|B        gas model (default A, the paper's)
  --inviscid         the paper's inviscid gas (default: viscous, laminar air)
  --voidage centre|divided   (default centre, the paper's)
  --voidage-smoothing L  spread the particles' solid volume by diffusion over L m (default 0: none;
                     coupling/VoidageSmoother.h)
  --fluid-velocity cell|interpolated   gas velocity at the particle (default cell, the paper's)
  --steps N          DEM steps per CFD step (default 10)
$(dem_numerics_usage)
$PRESETS_USAGE (the FB keeps its --cell)
  --ramp T           the gas inflow grows from 0 to u0 over T s (default 0.1, as the RFB's; 0: at once)
  --restart FILE     settled DEM bed with run_info.txt next to it (default:
                     bed_settled.restart of the settle folder, made when missing or when its
                     depth, height, settle time or seed differ from the options)
  --seed N           random seed of the initial lattice's velocities (make_initial_bed.py --seed;
                     default its own): another seed settles another bed of the same statistics, for
                     the seed-to-seed spread of a result (settle folder -S<N>)
  --settle T         settle time of the DEM-only step in s (default 0.5)
  --settle-dir DIR   folder of the settle step (default cases/fb-paper/run/settle-<variant>, with
                     -T<settle>-H<height>-D<depth> appended when these are not the defaults, -S<seed>
                     for --seed)
  --settle-only      stop after the settle step
  --height H         box height (gas outlet, DEM lid) in m (default 0.25)
  --slice-depth D    depth of the reduced slice in m (default 0.006 = 3 d)
  --cell C           target CFD cell size in m (default 0.005, the paper's; n = round(L / C))
  --plenum N         particle-free cell rows of the gas mesh below the distributor plate z = 0
                     (default 0: the inlet is the plate)
  --cone-height H    spray cone height in m: apex H above the settled bed surface, pointing
                     down to it (default 0.048, the RFB's cone)
  --half-angle DEG   spray cone half-angle (default 30)
  --coat-start T     the spray opens T s into the coupled run, once the bed bubbles (default: the
                     ramp + 0.7 s; the bed first rises as a plug and falls back, docs/design.md#spray-start)
  --track-seed N     seed of the choice of the 100 particles whose C_m(t) the paper's circulation
                     estimator samples every 1.5 ms (VTK-particles/tracked.txt; default 1)
  --write T          field write interval in s (default: reduced 0.02, full 0.05)
  --dump-every N     DEM steps between particle dumps (default: reduced 2000, full 6000)
  --run-dir DIR      output folder (default run/<variant>-<M>umf inside the case)
  --resume           continue the run in the run folder from its last complete checkpoint (written
                     at every written time, docs/checkpoints.md) up to --end, with the options it was
                     started with (give them again: a run whose case files they change is refused)
  -h, --help         this text
USAGE
}

caseDir="" variant=full multiple=1.8 end="" np=1 model=A viscous=true voidage=centre fluidVelocity=cell steps=10 ramp=0.1 restart=""
settle=0.5 settleOnly=0 height=0.25 heightSet=0 sliceDepth=0.006 cell=0.005 plenum=0 coneHeight=0.048 halfAngle=30
write="" dumpEvery="" runDir="" settleDir="" coatStart="" trackSeed=1 resume=0 smoothing=0 seed=""
preset_defaults "$@"
while [[ $# -gt 0 ]]; do
    case "$1" in
        --case) need "$@"; caseDir="$2"; shift 2 ;;
        --reduced) variant=reduced; shift ;;
        --full) variant=full; shift ;;
        --umf-multiple) need "$@"; multiple="$2"; shift 2 ;;
        --end) need "$@"; end="$2"; shift 2 ;;
        --np) need "$@"; np="$2"; shift 2 ;;
        --model) need "$@"; model="$2"; shift 2 ;;
        --inviscid) viscous=false; shift ;;
        --voidage) need "$@"; voidage="$2"; shift 2 ;;
        --voidage-smoothing) need "$@"; smoothing="$2"; shift 2 ;;
        --fluid-velocity) need "$@"; fluidVelocity="$2"; shift 2 ;;
        --steps) need "$@"; steps="$2"; shift 2 ;;
        --dem-dt|--kn|--skin|--guards) need "$@"; dem_numerics_option "$1" "$2"; shift 2 ;;
        --preset) need "$@"; shift 2 ;;  # applied by preset_defaults
        --ramp) need "$@"; ramp="$2"; shift 2 ;;
        --restart) need "$@"; restart="$2"; shift 2 ;;
        --settle) need "$@"; settle="$2"; shift 2 ;;
        --settle-only) settleOnly=1; shift ;;
        --seed) need "$@"; seed="$2"; shift 2 ;;
        --settle-dir) need "$@"; settleDir="$2"; shift 2 ;;
        --height) need "$@"; height="$2"; heightSet=1; shift 2 ;;
        --slice-depth) need "$@"; sliceDepth="$2"; shift 2 ;;
        --cell) need "$@"; cell="$2"; shift 2 ;;
        --plenum) need "$@"; plenum="$2"; shift 2 ;;
        --cone-height) need "$@"; coneHeight="$2"; shift 2 ;;
        --half-angle) need "$@"; halfAngle="$2"; shift 2 ;;
        --coat-start) need "$@"; coatStart="$2"; shift 2 ;;
        --track-seed) need "$@"; trackSeed="$2"; shift 2 ;;
        --write) need "$@"; write="$2"; shift 2 ;;
        --dump-every) need "$@"; dumpEvery="$2"; shift 2 ;;
        --run-dir) need "$@"; runDir="$2"; shift 2 ;;
        --resume) resume=1; shift ;;
        -h|--help) usage; exit 0 ;;
        *) usage >&2; die "unknown option '$1'" ;;
    esac
done
[[ -n "$caseDir" ]] || die "--case is required"
number --ramp "$ramp"; positive --umf-multiple "$multiple"; integer --np "$np"; integer --steps "$steps"
[[ -z "$seed" ]] || integer --seed "$seed"
[[ -n "$seed" && -n "$restart" ]] && die "--seed settles a new bed; it does not apply to --restart FILE (a bed already settled)"
positive --settle "$settle"; positive --height "$height"; positive --slice-depth "$sliceDepth"
positive --cell "$cell"; [[ "$plenum" =~ ^[0-9]+$ ]] || die "--plenum expects a non-negative integer, got '$plenum'"
positive --cone-height "$coneHeight"; number --half-angle "$halfAngle"
awk -v a="$halfAngle" 'BEGIN { exit !(a > 0 && a < 90) }' || die "--half-angle must be in (0, 90), got '$halfAngle'"
[[ "$model" == A || "$model" == B ]] || die "--model must be A or B, got '$model'"
[[ "$voidage" == centre || "$voidage" == divided ]] || die "--voidage must be centre or divided, got '$voidage'"
[[ "$fluidVelocity" == cell || "$fluidVelocity" == interpolated ]] || die "--fluid-velocity must be cell or interpolated, got '$fluidVelocity'"
[[ -z "$end" ]] && { [[ "$variant" == reduced ]] && end=2.0 || end=5.0; }
positive --end "$end"; integer --track-seed "$trackSeed"; number --voidage-smoothing "$smoothing"
[[ -z "$coatStart" ]] && coatStart=$("$PYTHON" -c "print('%g' % (float('$ramp') + 0.7))")
number --coat-start "$coatStart"
awk -v s="$coatStart" -v e="$end" 'BEGIN { exit !(s >= e) }' && echo "Allrun: warning: --coat-start $coatStart s is not before --end $end s: nothing will be coated"
[[ -z "$write" ]] && { [[ "$variant" == reduced ]] && write=0.02 || write=0.05; }
[[ "$resume" == 1 ]] && resume_check "${runDir:-$caseDir/run/$variant-${multiple}umf}"
positive --write "$write"
write=$("$PYTHON" -c "print(min(float('$write'), float('$end')))")  # at least the last time is written
[[ -z "$dumpEvery" ]] && { [[ "$variant" == reduced ]] && dumpEvery=2000 || dumpEvery=6000; }
integer --dump-every "$dumpEvery"
for tool in "$BIN/cfdDemFoam" "$BIN/rfb-umf" "$BIN/liggghts-rfb"; do
    [[ -x "$tool" ]] || die "$tool not built: run scripts/setup.sh (or cmake --build build)"
done
for tool in blockMesh foamToVTK; do command -v "$tool" >/dev/null || die "$tool (OpenFOAM) not on PATH"; done
"$PYTHON" -c "import numpy, matplotlib" 2>/dev/null || die "$PYTHON cannot import numpy and matplotlib"
launch=()
if [[ "$np" -gt 1 ]]; then
    mpi_launch "$np"
    for tool in decomposePar reconstructPar; do command -v "$tool" >/dev/null || die "$tool (OpenFOAM) not on PATH"; done
fi
dem_numerics_finish  # dt, kn, guardsWarnOnly
if [[ "$variant" == full ]]; then
    depth=$("$PYTHON" -c "from rfbcoating import params as p; print(p.read()['depth0'])"); periodic=0
else depth="$sliceDepth"; periodic=1; fi

key() { sed -n "s/^$1=//p" "$2" | tail -1; }
same() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 == b + 0) }'; }

# ---- 1. settle (DEM only)
if [[ -z "$restart" ]]; then
    if [[ -z "$settleDir" ]]; then
        settleDir="$caseDir/run/settle-$variant"
        same "$settle" 0.5 && same "$height" 0.25 && { [[ "$variant" == full ]] || same "$depth" 0.006; } ||
            settleDir+="-T$settle-H$height-D$depth"
        [[ -n "$seed" ]] && settleDir+="-S$seed"
    fi
    restart="$settleDir/bed_settled.restart"
    info="$settleDir/run_info.txt"
    # one settle per folder: a second driver that needs it (two runs started together) waits for the
    # first's, instead of settling into the same files at once
    mkdir -p "$(dirname "$settleDir")"
    exec 8> "$settleDir.lock"
    flock 8 || die "cannot lock $settleDir.lock"
    if [[ -f "$restart" && -f "$info" ]] && same "$(key depth "$info")" "$depth" && same "$(key height "$info")" "$height" \
        && same "$(key settle "$info")" "$settle" && [[ "$(key seed "$info")" == "$seed" ]] \
        && [[ -n "$(key bed_height "$info")" ]]; then
        echo "Allrun: using the settled bed $restart"
    else
        mkdir -p "$settleDir"; settleDir="$(cd "$settleDir" && pwd)"
        rm -f "$settleDir"/{bed_initial.data,bed_initial.json,bed_settled.restart,bed_settled.dump,log.liggghts,screen.txt,run_info.txt,profile.csv,settle.png}
        geo=(--depth "$depth" --height "$height"); [[ "$periodic" == 1 ]] && geo+=(--periodic)
        "$PYTHON" "$FBDIR/make_initial_bed.py" --out "$settleDir/bed_initial.data" "${geo[@]}" ${seed:+--seed "$seed"}
        N=$("$PYTHON" -c "import json; print(json.load(open('$settleDir/bed_initial.json'))['N'])")
        printf "variant=%s\ndepth=%s\nperiodic=%s\nheight=%s\nsettle=%s\nseed=%s\nnp=%s\n" \
            "$variant" "$depth" "$periodic" "$height" "$settle" "$seed" "$np" > "$settleDir/run_info.txt"
        echo "Allrun: settling $N particles under gravity for $settle s ($variant, depth $depth m, np $np) -> $settleDir"
        start=$(date +%s.%N)
        "${launch[@]}" "$BIN/liggghts-rfb" -in "$FBDIR/DEM/in.settle" -log "$settleDir/log.liggghts" \
            -var settle "$settle" -var depth "$depth" -var height "$height" -var periodic "$periodic" \
            -var data "$settleDir/bed_initial.data" -var out "$settleDir" -var fbDir "$FBDIR" -var commonDir "$COMMON" \
            > "$settleDir/screen.txt" 2>&1 ||
            { status=$?; echo "Allrun: error: LIGGGHTS settle failed with exit status $status: see $settleDir/screen.txt" >&2; exit "$status"; }
        check_ranks "$settleDir/screen.txt" "$np"
        wall=$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f", e - s }')
        echo "wall_total_s=$wall" >> "$settleDir/run_info.txt"
        "$PYTHON" "$FBDIR/settle_post.py" "$settleDir" || die "settle post-processing failed"
        echo "Allrun: settle took $wall s"
    fi
    exec 8>&-
fi
[[ -f "$restart" ]] || die "settled DEM bed $restart not found"
restart="$(cd "$(dirname "$restart")" && pwd)/$(basename "$restart")"
info="$(dirname "$restart")/run_info.txt"
[[ -f "$info" ]] || die "$info (depth, periodic, N, height, bed height of the settled bed) not found next to the restart"
[[ "$settleOnly" == 1 ]] && { echo "Allrun: --settle-only: done ($info)"; exit 0; }
depth=$(key depth "$info"); periodic=$(key periodic "$info"); rheight=$(key height "$info")
bedHeight=$(key bed_height "$info"); N=$(key N "$info"); settleT=$(key settle "$info")
# the DEM clock (and fix spray/coating's) continues from the settle: the coupled run starts at it
clockOrigin="${settleT:-0}"
sprayOn=$("$PYTHON" -c "print('%.9g' % (float('$clockOrigin') + float('$coatStart')))")
[[ -n "$depth" && -n "$periodic" && -n "$rheight" && -n "$bedHeight" && -n "$N" ]] ||
    die "$info lacks one of depth= periodic= height= bed_height= N="
[[ "$heightSet" == 1 ]] && ! same "$height" "$rheight" && die "--height $height differs from the restart's box height $rheight"
height="$rheight"
[[ "$periodic" == 1 ]] && rvariant=reduced || rvariant=full
[[ "$rvariant" == "$variant" ]] || echo "Allrun: note: the restart is a $rvariant bed (periodic=$periodic): running it as such"
variant="$rvariant"

umfOut=$("$BIN/rfb-umf" --G 1 --multiple "$multiple") || die "rfb-umf failed"
u0=$(sed -n 's/^u0 = .* = \([0-9.e+-]*\) m\/s$/\1/p' <<< "$umfOut")
umf=$(sed -n 's/^u_mf = \([0-9.e+-]*\) m\/s.*$/\1/p' <<< "$umfOut")
[[ -n "$u0" && -n "$umf" ]] || die "rfb-umf gave no u0 / u_mf"

# ---- 2. coupled run
inletU="type fixedValue; value uniform (0 0 0);"  # set by the solver (couplingProperties/distributor)
[[ -z "$runDir" ]] && runDir="$caseDir/run/$variant-${multiple}umf"
mkdir -p "$runDir"; runDir="$(cd "$runDir" && pwd)"
fill() {  # fill FILE: replace the @NAME@ placeholders
    sed -e "s|@MODEL@|$model|; s|@VISCOUS@|$viscous|; s|@VOIDAGE@|$voidage|; s|@SMOOTHING@|$smoothing|; s|@FLUIDVELOCITY@|$fluidVelocity|; s|@FBDIR@|$FBDIR|; s|@INLETU@|$inletU|" \
        -e "s|@U0@|$u0|g; s|@MULTIPLE@|$multiple|; s|@DT@|$dt|; s|@NSTEPS@|$steps|; s|@HEIGHT@|$height|" \
        -e "s|@RESTART@|$restart|; s|@COMMON@|$COMMON|; s|@PERIODIC@|$periodic|; s|@DEPTH@|$depth|" \
        -e "s|@BEDHEIGHT@|$bedHeight|; s|@CONEHEIGHT@|$coneHeight|; s|@HALFANGLE@|$halfAngle|; s|@DUMPEVERY@|$dumpEvery|; s|@COATSTART@|$coatStart|; s|@SPRAYON@|$sprayOn|; s|@CLOCKORIGIN@|$clockOrigin|; s|@RAMP@|$ramp|" \
        -e "s|@PROGRESS@|0.01|; s|@END@|$end|; s|@WRITE@|$write|; s|@NP@|$np|; s|@KN@|$kn|; s|@SKIN@|$skinOverride|; s|@GUARDSWARNONLY@|$guardsWarnOnly|" "$1"
}
settledDump="$(dirname "$restart")/bed_settled.dump"
[[ -f "$settledDump" ]] || die "$settledDump (the settled bed's particles) not found next to the restart"
make_case() {  # make_case DIR: the case files of these options in DIR (no mesh)
    cp -r "$COMMON/fb_cfd/"{0,constant,system,DEM} "$1/"
    fill "$1/constant/couplingProperties.template" > "$1/constant/couplingProperties"
    fill "$1/system/controlDict.template" > "$1/system/controlDict"
    for f in system/decomposeParDict 0/U; do fill "$1/$f" > "$1/$f.tmp" && mv "$1/$f.tmp" "$1/$f"; done
    rm "$1/constant/couplingProperties.template" "$1/system/controlDict.template"
    "$PYTHON" "$COMMON/choose_tracked.py" "$settledDump" "$trackSeed" "$1/DEM/tracked.in" || die "could not choose the tracked particles"
}
if [[ "$resume" == 1 ]]; then
    resume_run "$runDir" constant/couplingProperties system/decomposeParDict DEM/in.liggghts DEM/tracked.in
else
    rm -rf "$runDir"/{0,constant,system,DEM,processor*,postProcessing,VTK,VTK-particles,checkpoints,[0-9]*} \
           "$runDir"/{log.*,screen.liggghts,mesh.json,run_info.txt,summary.txt,summary.json,*.png}
    make_case "$runDir"
    mkdir -p "$runDir/postProcessing" "$runDir/VTK-particles"
fi
# the run's settings (rewritten on --resume: the new --end)
cat > "$runDir/run_info.txt" <<EOF
variant=$variant
N=$N
depth=$depth
periodic=$periodic
height=$height
bed_height=$bedHeight
settle=$settleT
restart=$restart
umf=$umf
u0=$u0
multiple=$multiple
end=$end
np=$np
model=$model
viscous=$viscous
voidage=$voidage
fluid_velocity=$fluidVelocity
steps=$steps
ramp=$ramp
dt=$dt
kn=$kn
cone_height=$coneHeight
half_angle=$halfAngle
plenum=$plenum
coat_start=$coatStart
track_seed=$trackSeed
EOF

if [[ "$resume" == 0 ]]; then
    meshArgs=(--depth "$depth" --height "$height" --cell "$cell" --plenum "$plenum"); [[ "$periodic" == 1 ]] && meshArgs+=(--periodic)
    "$PYTHON" "$COMMON/fb_mesh.py" "$runDir" "${meshArgs[@]}"
    blockMesh -case "$runDir" > "$runDir/log.blockMesh" 2>&1 || die "blockMesh failed: see $runDir/log.blockMesh"
fi

echo "Allrun: $variant FB, $N particles, 1 G, u0 = $u0 m/s = $multiple u_mf (u_mf $umf m/s), model $model," \
     "viscous $viscous, voidage $voidage, fluid velocity $fluidVelocity, ramp $ramp s, $end s, np $np -> $runDir"
start=$(date +%s.%N)
run_cfd_dem_foam "$runDir" "$np" "$([[ "$resume" == 1 ]] && echo resume)"
wall=$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f", e - s }')
echo "wall_coupled_s=$wall" >> "$runDir/run_info.txt"
echo "Allrun: cfdDemFoam took $wall s"
foamToVTK -case "$runDir" > "$runDir/log.foamToVTK" 2>&1 || echo "Allrun: warning: foamToVTK failed (see log)"
"$PYTHON" "$FBDIR/plot_fb.py" "$runDir" || die "plotting failed"
# the run in the results format rfb-results/1 (docs/results-format.md), read back before the driver ends
"$PYTHON" "$COMMON/write_results.py" "$runDir" --kind fb --case "$(basename "$caseDir")" --G 1 \
    --u0-over-umf "$multiple" --notes "$variant bed, model $model, voidage $voidage" ||
    die "$runDir/results: rfb-results/1 not written or not valid (write_results.py)"
preset_report "$runDir/summary.txt"
