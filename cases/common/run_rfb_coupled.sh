#!/bin/bash
# Coupled RFB case driver (used by cases/rfb-reduced/Allrun and cases/rfb-paper/Allrun):
# copies the template cases/common/rfb_cfd into a run folder, fills in couplingProperties,
# makes the annulus mesh, starts from the spun-up DEM bed of cases/rfb-dem, runs cfdDemFoam
# (serial, or -parallel under the MPI launcher $RFB_MPIEXEC, default mpirun), converts to VTK and
# plots. A failed step stops the driver with that step's exit status and its log's name.
set -euo pipefail

COMMON="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$COMMON/driver_lib.sh"  # ROOT, BIN, PYTHON, MPIEXEC, WM_PROJECT_DIR; die, need, number, mpi_launch, run_logged, check_ranks

usage() {
    cat <<USAGE
Usage: Allrun [options]
  --G G              centrifugal acceleration at the wall in g (default 10; paper: 10 20 40)
  --umf-multiple M   superficial gas velocity u0 = M u_mf(G) (default 1.8; paper: 1.8 2.1)
  --umf ramp|annulus|wenyu  which u_mf (docs/design.md#u_mf):
                     ramp (default): the model's own, measured as an experimenter does from a
                       simulated pressure ramp on the reduced slice (validation/rfb_umf_ramp.py:
                       packed-bed line meeting the plateau), per G, voidage method, filter (and its wall), swirl,
                       gas model and coupling interval, the mean over the ramps of --umf-seeds beds;
                       cached in cases/rfb-reduced/run/umf-ramp/ and made when missing or of another run version (1-1.5 min
                       per bed, plus the spin-up of each bed at that G, about 1.5 min);
                     annulus: the fast estimate, Ergun over the packed annulus with U = u0 R / r;
                     wenyu: Wen & Yu at omega^2 R (blows the paper's bed onto the filter at 1.8 of it);
                     build/bin/rfb-umf prints the formula values
  --umf-seeds N      --umf ramp: the beds whose ramps u_mf is the mean of, seeds 1..N of the spin-up's
                     initial velocities (default 3: one ramp measures u_mf to about 4 %)
  --end T            simulated time in s (default: reduced 1.0, full 0.5)
  --coat-start T     the spray opens T s into the run, once the bed is fluidized (default: the
                     ramp + 0.2 s, docs/design.md#spray-start)
  --cone-height H    spray cone height in m (default: the packed inner bed radius, measured on the
                     spun-up bed the run starts from)
  --half-angle DEG   spray cone half-angle in degrees (default 30)
  --spray-zone lab|vessel  where the cone is at rest: lab (default: the paper's stationary nozzle on
                     the bag filter; the bed turns through it) or vessel (it turns with the vessel:
                     a particle enters it only by moving relative to the vessel; rotating frame
                     only; a study of what the paper's circulation time measures,
                     validation/paper/cone_height.py)
  --np N             MPI ranks (default 1; the launcher is \$RFB_MPIEXEC, default mpirun)
  --model A|B        gas model (default A, the paper's)
  --inviscid         the paper's inviscid gas (default: viscous, laminar air)
  --voidage centre|divided   (default centre, the paper's)
  --drag ErgunWenYu|DiFelice|Beetstra  drag law (default ErgunWenYu, the paper's eqs. 5, 6, 13, 14)
  --voidage-smoothing L  spread the particles' solid volume by diffusion over L m (default 0: none;
                     coupling/VoidageSmoother.h)
  --fluid-velocity cell|interpolated   gas velocity at the particle (default cell, the paper's;
                     interpolated: cell-point interpolation at the particle's position)
  --steps N          DEM steps per CFD step (default 10)
$(dem_numerics_usage)
$PRESETS_USAGE
  --radial-cells N   gas cells across the annulus (default 12, the paper's); --grading G the radial
                     width of the cell at the wall over that at the filter (default 0.5: finer at
                     the wall, where the bed is); --tangential-cells N, a multiple of 3 (default 30)
  --ramp T           the gas inflow grows from 0 to u0 over T s (default 0.1; 0: at once)
  --swirl slip|none|vessel  tangential gas velocity at the distributor: slip (default): that of the
                     cell next to it, the paper's "slip wall" (docs/design.md#gas-path); none: at rest
                     in the lab; vessel: co-rotating with the distributor
  --filter R         bag filter radius in m: gas outlet and inner DEM wall (default 0.02)
  --filter-wall lab|lab-mesh|frame  the bag filter's wall for the particles: at rest in the lab
                     (the paper's stationary filter): lab (default), a primitive cylinder whose
                     surface turns at -omega in the rotating frame; lab-mesh, a 240-gon mesh turned
                     at -omega (the model before 2026-12-24, 1.2-1.3x dearer: it re-neighbours);
                     or frame: turning with the vessel (the earliest model)
  --held-force axial|cartesian  how the gas force set at a coupling step is held over the DEM
                     steps of the interval: in each particle's cylindrical basis about the vessel
                     axis, turning with it (default), or in fixed Cartesian components (before
                     2026-12-20; in the lab frame it pushes the bed forward,
                     docs/verification-coupling.md#the-lab-frame-bed-runs-further-ahead-than-the-rotating-frame-bed)
  --vessel-wall primitive|mesh  the vessel's wall for the particles in the rotating frame: a
                     primitive cylinder (default, exact) or the lab frame's 240-gon STL held at rest
                     (a diagnostic: it separates the polygonal wall from the frame when the frames
                     are compared, docs/verification-coupling.md#the-lab-frame-bed-runs-further-ahead-than-the-rotating-frame-bed)
  --frame rotating|lab  rotating frame for gas and particles (default), or the lab frame:
                     gas at rest frame, turning STL cylinder in LIGGGHTS (cases/rfb-dem/DEM/frame_lab.in)
  --lab-walls move|primitive  the lab frame's vessel for the particles: the 240-gon STL turned by
                     move/mesh (default), or the exact cylinder with a turning surface (fix
                     wall/gran/turning; its own spun-up bed, <variant>-lab-primitive), as
                     cases/rfb-dem/Allrun --lab-walls
  --restart FILE     spun-up DEM bed (default: cases/rfb-dem/run/<variant>-<frame>[-G<G>]/bed_spunup.restart,
                     the bed spun up at this G (no suffix at 10 G),
                     made by cases/rfb-dem/Allrun when missing); bed_spunup.dump and run_info.txt
                     must lie next to it
  --coating residence|flux|shadow   coating model of fix spray/coating (default residence, the
                     paper's eq. 19: C_m in DEM steps in the zone); flux: 1e-4 kg/s shared by the
                     particles in the zone by projected area; shadow: the same on 2000 rays, a particle
                     hidden behind another stays dry (C_m in kg; Cv does not depend on the rate)
  --track-seed N     seed of the choice of the 100 particles whose C_m(t) the paper's circulation
                     estimator samples every 1.5 ms (VTK-particles/tracked.txt; default 1)
  --run-dir DIR      output folder (default run/<variant>-G<G>-<M>umf[-annulus|-wenyu]-<frame> inside the case)
  --resume           continue the run in the run folder from its last complete checkpoint (written
                     at every written time, docs/checkpoints.md) up to --end, with the options it was
                     started with (give them again: a run whose case files they change is refused)
  -h, --help         this text
USAGE
}

sprayZone=lab coating=residence drag=ErgunWenYu radialCells=12 tangentialCells=30 grading=0.5 smoothing=0 resume=0 swirl=slip filterWall=lab vesselWall=primitive labWalls=move heldForce=axial trackSeed=1 umf=ramp umfSeeds=3 coatStart="" coneHeight="" halfAngle=30 ramp=0.1 frame=rotating filter=0.02 variant="" caseDir="" G=10 multiple=1.8 end="" np=1 model=A viscous=true voidage=centre fluidVelocity=cell steps=10 restart="" runDir=""
preset_defaults "$@"
while [[ $# -gt 0 ]]; do
    case "$1" in
        --variant) need "$@"; variant="$2"; shift 2 ;;
        --case) need "$@"; caseDir="$2"; shift 2 ;;
        --G) need "$@"; G="$2"; shift 2 ;;
        --umf-multiple) need "$@"; multiple="$2"; shift 2 ;;
        --umf) need "$@"; umf="$2"; shift 2 ;;
        --umf-seeds) need "$@"; umfSeeds="$2"; umfSeedsGiven=1; shift 2 ;;
        --coat-start) need "$@"; coatStart="$2"; shift 2 ;;
        --cone-height) need "$@"; coneHeight="$2"; shift 2 ;;
        --half-angle) need "$@"; halfAngle="$2"; shift 2 ;;
        --spray-zone) need "$@"; sprayZone="$2"; shift 2 ;;
        --track-seed) need "$@"; trackSeed="$2"; shift 2 ;;
        --coating) need "$@"; coating="$2"; shift 2 ;;
        --swirl) need "$@"; swirl="$2"; shift 2 ;;
        --filter-wall) need "$@"; filterWall="$2"; shift 2 ;;
        --vessel-wall) need "$@"; vesselWall="$2"; shift 2 ;;
        --lab-walls) need "$@"; labWalls="$2"; shift 2 ;;
        --held-force) need "$@"; heldForce="$2"; shift 2 ;;
        --end) need "$@"; end="$2"; shift 2 ;;
        --np) need "$@"; np="$2"; shift 2 ;;
        --model) need "$@"; model="$2"; shift 2 ;;
        --inviscid) viscous=false; shift ;;
        --voidage) need "$@"; voidage="$2"; shift 2 ;;
        --drag) need "$@"; drag="$2"; shift 2 ;;
        --voidage-smoothing) need "$@"; smoothing="$2"; shift 2 ;;
        --fluid-velocity) need "$@"; fluidVelocity="$2"; shift 2 ;;
        --steps) need "$@"; steps="$2"; shift 2 ;;
        --dem-dt|--kn|--skin|--guards) need "$@"; dem_numerics_option "$1" "$2"; shift 2 ;;
        --preset) need "$@"; shift 2 ;;  # applied by preset_defaults
        --radial-cells) need "$@"; radialCells="$2"; shift 2 ;;
        --tangential-cells) need "$@"; tangentialCells="$2"; shift 2 ;;
        --grading) need "$@"; grading="$2"; shift 2 ;;
        --filter) need "$@"; filter="$2"; shift 2 ;;
        --frame) need "$@"; frame="$2"; shift 2 ;;
        --ramp) need "$@"; ramp="$2"; shift 2 ;;
        --restart) need "$@"; restart="$2"; shift 2 ;;
        --run-dir) need "$@"; runDir="$2"; shift 2 ;;
        --resume) resume=1; shift ;;
        -h|--help) usage; exit 0 ;;
        *) usage >&2; die "unknown option '$1'" ;;
    esac
done
[[ "$variant" == reduced || "$variant" == full ]] || die "--variant must be reduced or full"
[[ -n "$caseDir" ]] || die "--case is required"
number --ramp "$ramp"; positive --filter "$filter"; positive --G "$G"; positive --umf-multiple "$multiple"
G=$(awk -v g="$G" 'BEGIN { printf "%g", g }')  # one spelling per G (20.0 and 20 share a bed and a u_mf cache)
integer --np "$np"; integer --steps "$steps"; integer --track-seed "$trackSeed"; integer --umf-seeds "$umfSeeds"; number --voidage-smoothing "$smoothing"
dem_numerics_finish
integer --radial-cells "$radialCells"; integer --tangential-cells "$tangentialCells"; positive --grading "$grading"
(( tangentialCells % 3 == 0 )) || die "--tangential-cells must be a multiple of 3 (three 120-degree blocks), got '$tangentialCells'"
[[ "$frame" == rotating || "$frame" == lab ]] || die "--frame must be rotating or lab, got '$frame'"
[[ "$umf" == ramp || "$umf" == wenyu || "$umf" == annulus ]] || die "--umf must be ramp, annulus or wenyu, got '$umf'"
if [[ -n "${umfSeedsGiven:-}" && "$umf" != ramp ]]; then echo "Allrun: warning: --umf-seeds is for --umf ramp; with --umf $umf it is ignored" >&2; fi
positive --half-angle "$halfAngle"; awk -v a="$halfAngle" 'BEGIN { exit !(a < 90) }' || die "--half-angle must be in (0, 90), got '$halfAngle'"
[[ -n "$coneHeight" ]] && positive --cone-height "$coneHeight"
[[ "$swirl" == none || "$swirl" == vessel || "$swirl" == slip ]] || die "--swirl must be none, vessel or slip, got '$swirl'"
[[ "$filterWall" == lab || "$filterWall" == lab-mesh || "$filterWall" == frame ]] || die "--filter-wall must be lab, lab-mesh or frame, got '$filterWall'"
[[ "$filterWall" == frame && "$frame" == lab ]] && die "--filter-wall frame (turning with the vessel) needs --frame rotating"
[[ "$filterWall" == lab-mesh && "$frame" == lab ]] && die "--filter-wall lab-mesh (the mesh turned against the frame) needs --frame rotating; the lab frame's filter is a primitive at rest"
filterAtRest=1; [[ "$filterWall" == frame ]] && filterAtRest=0
filterMesh=0; [[ "$filterWall" == lab-mesh ]] && filterMesh=1
[[ "$sprayZone" == lab || "$sprayZone" == vessel ]] || die "--spray-zone must be lab or vessel, got '$sprayZone'"
[[ "$sprayZone" == vessel && "$frame" == lab ]] && die "--spray-zone vessel (a cone turning with the vessel) needs --frame rotating"
sprayZoneTurns=0; [[ "$sprayZone" == vessel ]] && sprayZoneTurns=1
[[ "$vesselWall" == primitive || "$vesselWall" == mesh ]] || die "--vessel-wall must be primitive or mesh, got '$vesselWall'"
[[ "$vesselWall" == mesh && "$frame" == lab ]] && die "--vessel-wall mesh (the STL at rest in the frame) needs --frame rotating; the lab frame always turns the STL"
vesselMesh=0; [[ "$vesselWall" == mesh ]] && vesselMesh=1
[[ "$labWalls" == move || "$labWalls" == primitive ]] || die "--lab-walls must be move or primitive, got '$labWalls'"
[[ "$labWalls" == primitive && "$frame" != lab ]] && die "--lab-walls primitive (the lab frame's turning cylinder) needs --frame lab; the rotating frame's vessel is --vessel-wall"
[[ "$heldForce" == axial || "$heldForce" == cartesian ]] || die "--held-force must be axial or cartesian, got '$heldForce'"
heldForceAxial=1; [[ "$heldForce" == cartesian ]] && heldForceAxial=0
[[ "$model" == A || "$model" == B ]] || die "--model must be A or B, got '$model'"
case "$coating" in  # fix spray/coating's model keyword; the unit of C_m in the results' manifest
    residence) coatingModel="residence"; cmUnit="DEM steps in the spray zone (fix spray/coating model residence)" ;;
    flux) coatingModel="flux 1e-4"; cmUnit="kg (fix spray/coating model flux 1e-4 kg/s)" ;;
    shadow) coatingModel="shadow 1e-4 2000"; cmUnit="kg (fix spray/coating model shadow 1e-4 kg/s, 2000 rays)" ;;
    *) die "--coating must be residence, flux or shadow, got '$coating'" ;;
esac
[[ "$voidage" == centre || "$voidage" == divided ]] || die "--voidage must be centre or divided, got '$voidage'"
[[ "$drag" == ErgunWenYu || "$drag" == DiFelice || "$drag" == Beetstra ]] || die "--drag must be ErgunWenYu, DiFelice or Beetstra, got '$drag'"
[[ "$drag" != ErgunWenYu && "$umf" == ramp ]] && die "--drag $drag needs --umf annulus or wenyu (the measured u_mf of --umf ramp is the paper's drag law's)"
[[ "$fluidVelocity" == cell || "$fluidVelocity" == interpolated ]] || die "--fluid-velocity must be cell or interpolated, got '$fluidVelocity'"
[[ -z "$end" ]] && { [[ "$variant" == reduced ]] && end=1.0 || end=0.5; }
positive --end "$end"
suffix=""; [[ "$umf" != ramp ]] && suffix="-$umf"
[[ "$fluidVelocity" != cell ]] && suffix+="-fluid$fluidVelocity"
awk -v l="$smoothing" 'BEGIN { exit !(l > 0) }' && suffix+="-smooth$smoothing"
[[ -z "$runDir" ]] && runDir="$caseDir/run/$variant-G$G-${multiple}umf$suffix-$frame"
[[ "$resume" == 1 ]] && resume_check "$runDir"
[[ -z "$coatStart" ]] && coatStart=$("$PYTHON" -c "print('%g' % (float('$ramp') + 0.2))")
number --coat-start "$coatStart"
awk -v s="$coatStart" -v e="$end" 'BEGIN { exit !(s >= e) }' && echo "Allrun: warning: --coat-start $coatStart s is not before --end $end s: nothing will be coated"
write=$("$PYTHON" -c "print(min(0.05, float('$end')))")  # at least the last time is written
for tool in "$BIN/cfdDemFoam" "$BIN/rfb-umf"; do [[ -x "$tool" ]] || die "$tool not built: run scripts/setup.sh"; done
launch=()
if [[ "$np" -gt 1 ]]; then mpi_launch "$np"; fi

if [[ -z "$restart" ]]; then
    # the bed spun up at this run's G: cases/rfb-dem/run/<variant>-<frame> at 10 G, ...-G<G> otherwise
    bedDir="$ROOT/cases/rfb-dem/run/$variant-$frame"
    [[ "$labWalls" == primitive ]] && bedDir+="-primitive"  # the bed spun up against the walls it runs with
    awk -v g="$G" 'BEGIN { exit !(g == 10) }' || bedDir="$bedDir-G$G"
    restart="$bedDir/bed_spunup.restart"
    # one spin-up per bed: a second driver that needs it waits for the first's
    mkdir -p "$(dirname "$bedDir")"
    exec 8> "$bedDir.lock"
    flock 8 || die "cannot lock $bedDir.lock"
    if [[ ! -f "$restart" ]]; then
        echo "Allrun: no spun-up bed at $restart: running cases/rfb-dem first (spin-up only, $G G)"
        demArgs=(--frame "$frame" --coat 0 --np "$np" --G "$G" --run-dir "$bedDir")
        [[ "$variant" == full ]] && demArgs+=(--full)
        [[ "$labWalls" == primitive ]] && demArgs+=(--lab-walls primitive)
        "$ROOT/cases/rfb-dem/Allrun" "${demArgs[@]}" ||
            { status=$?; echo "Allrun: error: the spin-up (cases/rfb-dem/Allrun) failed with exit status $status" >&2; exit "$status"; }
    fi
    exec 8>&-
fi
[[ -f "$restart" ]] || die "spun-up DEM bed $restart not found"
restart="$(cd "$(dirname "$restart")" && pwd)/$(basename "$restart")"
info="$(dirname "$restart")/run_info.txt"
[[ -f "$info" ]] || die "$info (depth, periodicity of the bed) not found next to the restart"
depth=$(sed -n 's/^depth=//p' "$info"); periodic=$(sed -n 's/^periodic=//p' "$info")
[[ -n "$depth" && -n "$periodic" ]] || die "$info lacks depth= or periodic="
bedG=$(sed -n 's/^G=//p' "$info")
bedLabWalls=$(sed -n 's/^lab_walls=//p' "$info")
if [[ "$frame" == lab && -n "$bedLabWalls" && "$bedLabWalls" != "$labWalls" ]]; then
    echo "Allrun: warning: the bed $restart was spun up with --lab-walls $bedLabWalls; this run has $labWalls (the wall contacts' history starts afresh)"
fi
# the DEM clock (and fix spray/coating's) continues from the spin-up: the coupled run starts at it
clockOrigin=$(sed -n 's/^spinup=//p' "$info"); [[ -n "$clockOrigin" ]] || clockOrigin=0
sprayOn=$("$PYTHON" -c "print('%.9g' % (float('$clockOrigin') + float('$coatStart')))")
if [[ -n "$bedG" ]] && awk -v a="$bedG" -v b="$G" 'BEGIN { exit !(a != b) }'; then
    echo "Allrun: warning: the bed $restart was spun up at $bedG G; this run is at $G G"
fi

omega=$("$PYTHON" -c "from rfbcoating import params as p; print(repr(p.omega_for_G($G)))")
bedDump="$(dirname "$restart")/bed_spunup.dump"
[[ -f "$bedDump" ]] || die "$bedDump (the spun-up bed's particles) not found next to the restart"
if [[ -z "$coneHeight" ]]; then  # the paper's: the packed inner bed radius, measured on the spun-up bed
    coneHeight=$("$PYTHON" -c "from rfbcoating.bed import analyse_bed; print('%.4f' % analyse_bed('$bedDump', $depth, 0.06, 0.001)['r_in'])") ||
        die "could not read the inner bed radius from $bedDump: give --cone-height"
fi
umfArgs=(--umf annulus)
case "$umf" in
    wenyu) umfArgs=(--umf wenyu) ;;
    ramp)
        # v4: the mean over the ramps of --umf-seeds beds, with the bag filter's wall of the default
        # since 2026-12-24 (fix wall/gran/turning); an earlier entry (v2, v3: one ramp of the default
        # bed, made before with the turned mesh) is measured again (docs/design.md#u_mf)
        umfVersion=v4
        umfCache="$ROOT/cases/rfb-reduced/run/umf-ramp/$umfVersion-G$G-$voidage-filter$filter-swirl$swirl-model$model-viscous$viscous-steps$steps-seeds$umfSeeds"
        [[ "$fluidVelocity" == cell ]] || umfCache+="-fluid$fluidVelocity"
        [[ "$filterWall" == lab ]] || umfCache+="-filterwall$filterWall"  # the ramp's run has the run's filter
        awk -v l="$smoothing" 'BEGIN { exit !(l > 0) }' && umfCache+="-smooth$smoothing"
        # one measurement per cache entry: a second run that needs it waits for the first's
        mkdir -p "$(dirname "$umfCache")"
        exec 9> "$umfCache.lock"
        flock 9 || die "cannot lock $umfCache.lock"
        # a mean measured by another solver version (its run_version, rfbcoating.runs.run_version),
        # or with no finite u_mf, is measured again, as a missing one is (umf_cache_is_current)
        if ! "$PYTHON" -c "import sys; from rfbcoating.runs import umf_cache_is_current; sys.exit(not umf_cache_is_current(sys.argv[1], sys.argv[2]))" \
                "$umfCache/umf_ramp.json" "$voidage"; then
            echo "Allrun: no u_mf measured by this solver version in $umfCache: measuring it (validation/rfb_umf_ramp.py, reduced slice, $G G, the ramps of $umfSeeds beds)"
            "$PYTHON" "$ROOT/validation/rfb_umf_ramp.py" --G "$G" --seeds "$umfSeeds" --voidage "$voidage" --voidage-smoothing "$smoothing" --filter "$filter" --filter-wall "$filterWall" --swirl "$swirl" \
                --model "$model" --steps "$steps" --fluid-velocity "$fluidVelocity" $([[ "$viscous" == false ]] && echo --inviscid) \
                --run-dir "$umfCache" > "$umfCache.log" 2>&1 || die "measuring u_mf failed: see $umfCache.log (or use --umf annulus)"
        fi
        exec 9>&-
        umfValue=$("$PYTHON" -c "import json, math, sys; v = json.load(open(sys.argv[1]))['umf_ramp']; sys.exit(1) if not math.isfinite(v) else print(repr(v))" "$umfCache/umf_ramp.json") ||
            die "$umfCache/umf_ramp.json holds no finite umf_ramp: see $umfCache/umf_ramp.png (or use --umf annulus)"
        echo "Allrun: u_mf measured by the pressure ramp: $umfValue m/s, the mean over $umfSeeds beds ($umfCache/umf_ramp.json)"
        umfArgs+=(--umf-value "$umfValue") ;;
esac
umfReport=$("$BIN/rfb-umf" --G "$G" --multiple "$multiple" "${umfArgs[@]}" --filter "$filter") || die "rfb-umf failed"
u0=$(sed -n 's/^u0 = .* = \([0-9.e+-]*\) m\/s$/\1/p' <<< "$umfReport")
grep '^warning' <<< "$umfReport" | sed 's/^/Allrun: rfb-umf: /' || true
[[ -n "$u0" ]] || die "rfb-umf gave no u0"

labFrame=0 gasOmega=$omega
[[ "$frame" == lab ]] && { labFrame=1; gasOmega=0; }
mkdir -p "$runDir"; runDir="$(cd "$runDir" && pwd)"
fill() {  # fill FILE: replace the @NAME@ placeholders
    sed -e "s|@GASOMEGA@|$gasOmega|; s|@LABFRAME@|$labFrame|; s|@RAMP@|$ramp|" -e "s|@MODEL@|$model|; s|@VISCOUS@|$viscous|; s|@VOIDAGE@|$voidage|; s|@SMOOTHING@|$smoothing|; s|@FLUIDVELOCITY@|$fluidVelocity|; s|@OMEGA@|$omega|" \
        -e "s|@U0@|$u0|; s|@MULTIPLE@|$multiple|; s|@UMF@|$umf|; s|@G@|$G|; s|@DT@|$dt|; s|@NSTEPS@|$steps|" \
        -e "s|@RESTART@|$restart|; s|@COMMON@|$COMMON|; s|@PERIODIC@|$periodic|; s|@DEPTH@|$depth|" \
        -e "s|@FILTER@|$filter|; s|@CONEHEIGHT@|$coneHeight|; s|@HALFANGLE@|$halfAngle|; s|@COATSTART@|$coatStart|; s|@SPRAYON@|$sprayOn|; s|@CLOCKORIGIN@|$clockOrigin|; s|@SWIRL@|$swirl|; s|@FILTERATREST@|$filterAtRest|; s|@FILTERMESH@|$filterMesh|; s|@PROGRESS@|0.01|; s|@END@|$end|; s|@WRITE@|$write|; s|@NP@|$np|" \
        -e "s|@KN@|$kn|; s|@SKIN@|$skinOverride|; s|@DRAG@|$drag|; s|@GUARDSWARNONLY@|$guardsWarnOnly|; s|@COATINGMODEL@|$coatingModel|; s|@SPRAYZONETURNS@|$sprayZoneTurns|; s|@VESSELMESH@|$vesselMesh|; s|@LABWALLS@|$labWalls|; s|@HELDFORCEAXIAL@|$heldForceAxial|" "$1"
}
make_case() {  # make_case DIR: the case files of these options in DIR (no mesh)
    cp -r "$COMMON/rfb_cfd/"{0,constant,system,DEM} "$1/"
    fill "$1/constant/couplingProperties.template" > "$1/constant/couplingProperties"
    fill "$1/system/controlDict.template" > "$1/system/controlDict"
    fill "$1/system/decomposeParDict" > "$1/system/decomposeParDict.tmp" && mv "$1/system/decomposeParDict.tmp" "$1/system/decomposeParDict"
    rm "$1/constant/couplingProperties.template" "$1/system/controlDict.template"
    # the paper's circulation estimator follows 100 randomly chosen particles (cases/common/circulation.py)
    "$PYTHON" "$COMMON/choose_tracked.py" "$bedDump" "$trackSeed" "$1/DEM/tracked.in" || die "could not choose the tracked particles"
}
if [[ "$resume" == 1 ]]; then
    resume_run "$runDir" constant/couplingProperties system/decomposeParDict DEM/in.liggghts DEM/tracked.in
else
    rm -rf "$runDir"/{0,constant,system,DEM,processor*,postProcessing,VTK,VTK-particles,checkpoints,[0-9]*} \
           "$runDir"/{log.*,screen.liggghts,summary.txt,*.png}  # nothing of an earlier run may pass for this one's
    make_case "$runDir"
    mkdir -p "$runDir/postProcessing" "$runDir/VTK-particles"
    demMeshArgs=(--dir "$runDir/constant/demMeshes" --depth "$depth" --filter "$filter"); [[ "$periodic" == 1 ]] && demMeshArgs+=(--periodic)
    "$PYTHON" "$ROOT/cases/rfb-dem/make_meshes.py" "${demMeshArgs[@]}" > /dev/null || die "make_meshes.py failed"
    meshArgs=(--depth "$depth" --filter "$filter" --nr "$radialCells" --ntheta "$tangentialCells" --grading "$grading")
    [[ "$periodic" == 1 ]] && meshArgs+=(--periodic --nz 1)
    "$PYTHON" "$COMMON/rfb_mesh.py" "$runDir" "${meshArgs[@]}"
    blockMesh -case "$runDir" > "$runDir/log.blockMesh" 2>&1 || die "blockMesh failed: see $runDir/log.blockMesh"
fi

echo "Allrun: $variant RFB, $frame frame, G = $G (omega $omega rad/s), u0 = $u0 m/s = $multiple u_mf, model $model," \
     "viscous $viscous, voidage $voidage, $end s, np $np -> $runDir"
echo "Allrun: spray cone height $coneHeight m, half-angle $halfAngle deg, at rest in the $sprayZone, spray on at t = $coatStart s"
start=$(date +%s)
run_cfd_dem_foam "$runDir" "$np" "$([[ "$resume" == 1 ]] && echo resume)"
echo "Allrun: cfdDemFoam took $(( $(date +%s) - start )) s"
foamToVTK -case "$runDir" > "$runDir/log.foamToVTK" 2>&1 || echo "Allrun: warning: foamToVTK failed (see log)"
postProcess -case "$runDir" -func writeCellCentres -time 0 > "$runDir/log.writeCellCentres" 2>&1 || echo "Allrun: warning: writeCellCentres failed (see log)"
"$PYTHON" "$COMMON/plot_coupled.py" "$runDir" --u0 "$u0" --omega "$omega" || die "plotting failed"
# the run in the results format rfb-results/1 (docs/results-format.md), read back before the driver ends
"$PYTHON" "$COMMON/write_results.py" "$runDir" --kind rfb --case "$(basename "$caseDir")" --G "$G" --u0 "$u0" \
    --u0-over-umf "$multiple" --notes "$variant slice, $frame frame, model $model, voidage $voidage, umf $umf, coating $coating" \
    --cm-unit "$cmUnit" ||
    die "$runDir/results: rfb-results/1 not written or not valid (write_results.py)"
preset_report "$runDir/summary.txt"
echo "Allrun: $(tail -1 "$runDir/summary.txt")"
