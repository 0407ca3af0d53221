# OpenFOAM side: applications built against Debian's libopenfoam (cmake/OpenFOAM.cmake).
add_subdirectory(cfdDemFoam)

# Probe: headers in the build tree match the installed libraries, and a mesh can be read.
rfb_add_openfoam_application(ofVersionCheck
  SOURCES probes/ofVersionCheck.C
  INCLUDE_DIRS finiteVolume/lnInclude meshTools/lnInclude
  LIBS finiteVolume meshTools)

add_test(NAME openfoam_probe_reads_blockmesh_case_and_matches_library
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/probes/run_probe.py
          --blockmesh ${RFB_OPENFOAM_BLOCKMESH} --probe $<TARGET_FILE:ofVersionCheck>
          --case ${CMAKE_CURRENT_SOURCE_DIR}/probes/case --project-dir ${RFB_OPENFOAM_PROJECT_DIR}
          --api ${RFB_OPENFOAM_API} --cells 24 --volume 0.024)
set_tests_properties(openfoam_probe_reads_blockmesh_case_and_matches_library PROPERTIES
  LABELS integration)

# Packed bed of frozen particles (tests/tools/packed_bed_ergun.py): the pressure gradient inside
# the bed within 0.2 % of the law (uniform: Ergun; two-layer: Ergun below, Wen & Yu above eps 0.8),
# the inlet-outlet drop equal to the gas' momentum balance, solid volume and exchanged drag
# conserved to round-off; both models, both voidage methods, 1 and 2 ranks; Beetstra's law
# against its own formula (its drag is model A's: the law must give F_d / eps).
foreach(variant "A;centre;1;cell;uniform;ErgunWenYu" "B;divided;1;interpolated;uniform;ErgunWenYu"
                "A;divided;2;interpolated;uniform;ErgunWenYu" "B;centre;1;cell;two-layer;ErgunWenYu"
                "A;divided;2;interpolated;two-layer;ErgunWenYu" "A;centre;1;cell;uniform;Beetstra"
                "B;centre;1;cell;uniform;Beetstra")
  list(GET variant 0 model)
  list(GET variant 1 method)
  list(GET variant 2 np)
  list(GET variant 3 fluid)
  list(GET variant 4 bed)
  list(GET variant 5 drag)
  if(drag STREQUAL "Beetstra")
    set(name packed_bed_pressure_drop_matches_beetstra_model${model}_${method}_${fluid}_np${np})
  elseif(bed STREQUAL "uniform")
    set(name packed_bed_pressure_drop_matches_ergun_model${model}_${method}_${fluid}_np${np})
  else()
    set(name packed_bed_across_eps_0_8_matches_ergun_and_wen_yu_model${model}_${method}_${fluid}_np${np})
  endif()
  add_test(NAME ${name}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/packed_bed_ergun.py
            --solver $<TARGET_FILE:cfdDemFoam> --blockmesh ${RFB_OPENFOAM_BLOCKMESH}
            --case ${PROJECT_SOURCE_DIR}/tests/cases/packed_bed --project-dir ${RFB_OPENFOAM_PROJECT_DIR}
            --model ${model} --voidage-method ${method} --fluid-velocity ${fluid} --np ${np} --bed ${bed}
            --drag ${drag})
  set_tests_properties(${name} PROPERTIES LABELS integration PROCESSORS ${np})
endforeach()

# The same bed frozen from a LIGGGHTS restart file (frozenCoeffs/restart).
add_test(NAME packed_bed_frozen_from_liggghts_restart_matches_ergun
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/packed_bed_ergun.py
          --solver $<TARGET_FILE:cfdDemFoam> --blockmesh ${RFB_OPENFOAM_BLOCKMESH}
          --case ${PROJECT_SOURCE_DIR}/tests/cases/packed_bed --project-dir ${RFB_OPENFOAM_PROJECT_DIR}
          --restart-from $<TARGET_FILE:liggghts-rfb>)
set_tests_properties(packed_bed_frozen_from_liggghts_restart_matches_ergun PROPERTIES LABELS integration)

# Two-way coupling pinned by closed forms (tests/tools/coupled_single_particle.py): LIGGGHTS
# particles in a one-cell column reach the drag law's terminal velocity (settling, upflow), share
# a cell's force by their sizes (shares); the gas-side sink from the written fields equals the
# forces LIGGGHTS holds, the solid volume LIGGGHTS' own, the column's momentum the particles' force.
foreach(scenario settling upflow shares)
  foreach(model A B)
    foreach(np 1 2)
      add_test(NAME coupled_single_particle_${scenario}_matches_drag_law_model${model}_np${np}
        COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/coupled_single_particle.py
                --solver $<TARGET_FILE:cfdDemFoam> --blockmesh ${RFB_OPENFOAM_BLOCKMESH}
                --project-dir ${RFB_OPENFOAM_PROJECT_DIR} --model ${model} --np ${np} --scenario ${scenario})
      set_tests_properties(coupled_single_particle_${scenario}_matches_drag_law_model${model}_np${np} PROPERTIES
        LABELS integration PROCESSORS ${np} TIMEOUT 300)
    endforeach()
  endforeach()
endforeach()

# The reduced coupled RFB case (tests/tools/coupled_smoke.py): serial, 0.4 s at 10 G, 1.8 u_mf
# (packed-annulus u_mf, the fast one), past the inflow ramp: the bed drop within 10 % of the
# fully fluidized value of the bed as it turns, under 1 % of the particles near the filter, and
# bounded; on two ranks, short: bounded, the ranks used.
add_test(NAME rfb_reduced_coupled_drop_carries_the_fluidized_bed_np1
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/coupled_smoke.py --np 1 --end 0.4 --window 0.2)
set_tests_properties(rfb_reduced_coupled_drop_carries_the_fluidized_bed_np1 PROPERTIES LABELS integration
  TIMEOUT 900)
add_test(NAME rfb_reduced_coupled_case_stays_bounded_np2
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/coupled_smoke.py --np 2 --end 0.015)
set_tests_properties(rfb_reduced_coupled_case_stays_bounded_np2 PROPERTIES LABELS integration
  PROCESSORS 2 TIMEOUT 900)

# The same physics in the lab frame: the gas at rest frame, the STL cylinder turning in LIGGGHTS
# (measured 1.002 of the load as the bed turns, against 0.995 in the rotating frame).
add_test(NAME rfb_reduced_coupled_lab_frame_drop_carries_the_fluidized_bed_np1
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/coupled_smoke.py --np 1 --end 0.4 --window 0.2 --frame lab)
set_tests_properties(rfb_reduced_coupled_lab_frame_drop_carries_the_fluidized_bed_np1 PROPERTIES LABELS integration
  TIMEOUT 900)

# Bad couplingProperties entries: a clear error naming the entry, non-zero exit, no crash.
foreach(entry model dragModel voidageMethod voidageSmoothingLength minVoidage maxCo fluidVelocity grid particles frozenFile swirl vesselOmega slipVesselOmega superficialVelocity distributorAxis distributorDirection overfilledCell noParallel)
  add_test(NAME cfdDemFoam_bad_input_${entry}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/solver_bad_input.py
            --solver $<TARGET_FILE:cfdDemFoam> --blockmesh ${RFB_OPENFOAM_BLOCKMESH}
            --case ${PROJECT_SOURCE_DIR}/tests/cases/packed_bed --project-dir ${RFB_OPENFOAM_PROJECT_DIR}
            --entry ${entry})
  set_tests_properties(cfdDemFoam_bad_input_${entry} PROPERTIES LABELS integration PROCESSORS 2)
endforeach()

# The voidage smoothing (voidageSmoothingLength) in the solver: the same field on 1 and 2 ranks
# bit for bit, the solid volume balance to round-off, a smoother field (tests/tools/smoothing_ranks.py).
add_test(NAME cfdDemFoam_voidage_smoothing_same_on_1_and_2_ranks_and_conservative
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/smoothing_ranks.py
          --solver $<TARGET_FILE:cfdDemFoam> --blockmesh ${RFB_OPENFOAM_BLOCKMESH} --project-dir ${RFB_OPENFOAM_PROJECT_DIR})
set_tests_properties(cfdDemFoam_voidage_smoothing_same_on_1_and_2_ranks_and_conservative PROPERTIES
  LABELS integration PROCESSORS 2 TIMEOUT 300)

# A diverging run (an empty vessel with swirl slip) stops with a message naming the part of the step
# and the time, exit 3, not a signal (openfoam-solver/cfdDemFoam/FloatingPointReport.H).
add_test(NAME cfdDemFoam_divergence_stops_with_a_message
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/divergence_message.py
          --solver $<TARGET_FILE:cfdDemFoam> --blockmesh ${RFB_OPENFOAM_BLOCKMESH} --project-dir ${RFB_OPENFOAM_PROJECT_DIR})
set_tests_properties(cfdDemFoam_divergence_stops_with_a_message PROPERTIES LABELS integration TIMEOUT 600)

# --preset fast|accurate of the RFB driver: the preset's numerics in the case, the study's measured
# speed and errors in summary.txt, explicit options winning (tests/tools/preset_run.py).
add_test(NAME rfb_driver_presets_set_the_numerics_and_report_them
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/preset_run.py)
set_tests_properties(rfb_driver_presets_set_the_numerics_and_report_them PROPERTIES LABELS integration TIMEOUT 900)

# --coating flux|shadow of the RFB driver: the model in the case and the DEM log, the spray's mass
# balance in coating.csv, C_m in kg in the results; --spray-zone vessel: the cone left in the frame,
# fewer entries than the lab-fixed cone (tests/tools/coating_model_run.py).
add_test(NAME rfb_driver_coating_models_keep_the_mass_balance
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/coating_model_run.py)
set_tests_properties(rfb_driver_coating_models_keep_the_mass_balance PROPERTIES LABELS integration TIMEOUT 900)

# A steady frozen packed annulus does not depend on the gas time step: dt 1.5e-4 s against 1.5e-5 s
# within 7 % (harmonic face conductance: 4.7 %; the linear one gave 10.9 %;
# tests/tools/packed_annulus_time_step.py, docs/verification-coupling.md).
add_test(NAME packed_annulus_steady_state_does_not_depend_on_the_time_step
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/packed_annulus_time_step.py
          --solver $<TARGET_FILE:cfdDemFoam>)
set_tests_properties(packed_annulus_steady_state_does_not_depend_on_the_time_step PROPERTIES LABELS integration TIMEOUT 900)

# Cells smaller than the particles (the frozen packed annulus on 48 radial cells): the voidage <= 0
# stop and the nearly-full-cell warning name voidageSmoothingLength, a floating-point trap carries
# the same note, and smoothing over one diameter lets the run end (tests/tools/small_cells_messages.py).
add_test(NAME small_cells_are_named_and_smoothing_cures_them
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/small_cells_messages.py
          --solver $<TARGET_FILE:cfdDemFoam>)
set_tests_properties(small_cells_are_named_and_smoothing_cures_them PROPERTIES LABELS integration TIMEOUT 900)

# The divided voidage on a periodic slice: every cell's solid volume is the particles' parts with
# the ones beyond the cyclic front and back wrapped to the other side, none outside the mesh
# (tests/tools/periodic_slice_voidage.py; the parts were lost there before, 6 % of a slice's solid).
add_test(NAME divided_voidage_wraps_parts_across_the_periodic_faces
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/periodic_slice_voidage.py
          --solver $<TARGET_FILE:cfdDemFoam> --blockmesh ${RFB_OPENFOAM_BLOCKMESH})
set_tests_properties(divided_voidage_wraps_parts_across_the_periodic_faces PROPERTIES LABELS integration TIMEOUT 300)

# --vessel-wall mesh|primitive of the RFB driver: the DEM wall fixes each asks for, every particle
# kept (tests/tools/vessel_wall_run.py).
add_test(NAME rfb_driver_vessel_wall_mesh_replaces_the_primitive
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/vessel_wall_run.py)
set_tests_properties(rfb_driver_vessel_wall_mesh_replaces_the_primitive PROPERTIES LABELS integration TIMEOUT 900)

# A short coupled run (reduced RFB, 5 CFD steps) clean under valgrind memcheck in our code; what it
# reports inside Debian's libraries is listed (tests/tools/memcheck_coupled.py, docs/sanitizers.md).
add_test(NAME cfdDemFoam_reduced_rfb_clean_under_memcheck
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/memcheck_coupled.py)
set_tests_properties(cfdDemFoam_reduced_rfb_clean_under_memcheck PROPERTIES LABELS integration TIMEOUT 900
  SKIP_RETURN_CODE 77)

# A full disk and a read-only folder (a small tmpfs; skipped where it cannot be mounted): a message
# naming the file, a non-zero exit, whole rows and a consistent checkpoints/latest (tests/tools/full_disk.py).
add_test(NAME cfdDemFoam_full_disk_and_read_only_folder_stop_with_a_message
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/full_disk.py
          --solver $<TARGET_FILE:cfdDemFoam> --blockmesh ${RFB_OPENFOAM_BLOCKMESH} --project-dir ${RFB_OPENFOAM_PROJECT_DIR})
set_tests_properties(cfdDemFoam_full_disk_and_read_only_folder_stop_with_a_message PROPERTIES
  LABELS integration TIMEOUT 600 SKIP_RETURN_CODE 77)

# ... and the entries of a LIGGGHTS-hosting case, on the single-particle column.
foreach(entry reservedVariable checkpointsKept startWithoutCheckpoint lostParticle demTimeStepTooLong outsideMesh)
  add_test(NAME cfdDemFoam_bad_input_${entry}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/solver_bad_input.py
            --solver $<TARGET_FILE:cfdDemFoam> --blockmesh ${RFB_OPENFOAM_BLOCKMESH}
            --case ${PROJECT_SOURCE_DIR}/tests/cases/single_particle --project-dir ${RFB_OPENFOAM_PROJECT_DIR}
            --entry ${entry})
  set_tests_properties(cfdDemFoam_bad_input_${entry} PROPERTIES LABELS integration)
endforeach()

# A coupled run killed with SIGKILL after a checkpoint and continued from it
# (tests/tools/coupled_resume.py, docs/checkpoints.md): particles without contacts on 1 and 2
# ranks, bit for bit against an uninterrupted run; the reduced RFB through its driver's --resume:
# every results row once and the same rows as the uninterrupted run, final statistics close.
foreach(np 1 2)
  add_test(NAME coupled_resume_is_bit_for_bit_np${np}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/coupled_resume.py --mode solver
            --solver $<TARGET_FILE:cfdDemFoam> --blockmesh ${RFB_OPENFOAM_BLOCKMESH}
            --project-dir ${RFB_OPENFOAM_PROJECT_DIR} --np ${np})
  set_tests_properties(coupled_resume_is_bit_for_bit_np${np} PROPERTIES LABELS integration PROCESSORS ${np} TIMEOUT 600)
endforeach()

# 5 %: the final statistics of the continued run differ from the uninterrupted run's by 0.15-0.29 %
# (measured, 2026-12-15: the restart's last-bit difference grown by the bed's chaos over 0.15 s);
# a continued run that lost its coating state would restart C_m from 0 halfway through the coating
# (not built in as a fault: an estimate, not a measurement).
add_test(NAME coupled_resume_rfb_reduced_no_gap_no_duplicate
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/coupled_resume.py --mode driver --tolerance 0.05)
set_tests_properties(coupled_resume_rfb_reduced_no_gap_no_duplicate PROPERTIES LABELS integration TIMEOUT 1500)

# The reduced coupled FB case (cases/fb-paper/smoke_test.py): serial, 1.2 s from a 0.2 s settle,
# the mean drop over [0.4, 1.2] s within 5 % of the bed's weight, and bounded; on two ranks,
# short: bounded, the ranks used.
add_test(NAME fb_reduced_coupled_drop_carries_the_bed_weight_np1
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cases/fb-paper/smoke_test.py --np 1 --end 1.2 --window 0.4 --settle 0.2)
set_tests_properties(fb_reduced_coupled_drop_carries_the_bed_weight_np1 PROPERTIES LABELS integration TIMEOUT 900)
add_test(NAME fb_reduced_coupled_case_stays_bounded_np2
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cases/fb-paper/smoke_test.py --np 2 --end 0.02 --settle 0.2)
set_tests_properties(fb_reduced_coupled_case_stays_bounded_np2 PROPERTIES LABELS integration
  PROCESSORS 2 TIMEOUT 900)
# --seed N settles another bed (other initial velocities, the same lattice), reused only for its seed
add_test(NAME fb_settle_seed_gives_another_bed
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/fb_settle_seed.py)
set_tests_properties(fb_settle_seed_gives_another_bed PROPERTIES LABELS integration TIMEOUT 300)
# The same FB slice with stock DPMFoam (cases/fb-dpmfoam/smoke_test.py): 30 steps from our settled
# bed, every particle in the box, drop within [0.5, 5] bed weights, results/ readable (about 25 s).
add_test(NAME fb_dpmfoam_case_runs_bounded_and_writes_results
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cases/fb-dpmfoam/smoke_test.py --steps 30)
set_tests_properties(fb_dpmfoam_case_runs_bounded_and_writes_results PROPERTIES LABELS integration TIMEOUT 300
  RESOURCE_LOCK fb_dpmfoam_settled_bed)
# A 2-rank run in two pieces, the second `Allrun --resume` without --np: it must continue on the
# first piece's ranks (it once started "-np" as the command, the launcher being unset).
add_test(NAME fb_dpmfoam_resume_keeps_the_rank_count
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cases/fb-dpmfoam/smoke_test.py --steps 20 --np 2 --resume)
set_tests_properties(fb_dpmfoam_resume_keeps_the_rank_count PROPERTIES LABELS integration TIMEOUT 300
  PROCESSORS 2 RESOURCE_LOCK fb_dpmfoam_settled_bed)

# Gas-side frame terms (Coriolis, centrifugal, transformed inflow): the gas alone in the RFB
# annulus against the analytic sink + free vortex, and the rotating-frame run against the
# lab-frame run on the same mesh (tests/tools/gas_frame_swirl.py).
foreach(variant "vessel;viscous" "none;inviscid")
  list(GET variant 0 swirl)
  list(GET variant 1 gas)
  set(flags "")
  if(gas STREQUAL "inviscid")
    set(flags "--inviscid")
  endif()
  add_test(NAME gas_frame_terms_match_free_vortex_swirl_${swirl}_${gas}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/gas_frame_swirl.py
            --solver $<TARGET_FILE:cfdDemFoam> --blockmesh ${RFB_OPENFOAM_BLOCKMESH}
            --postprocess ${RFB_OPENFOAM_POSTPROCESS} --project-dir ${RFB_OPENFOAM_PROJECT_DIR}
            --frame rotating --swirl ${swirl} ${flags} --compare-frames)
  set_tests_properties(gas_frame_terms_match_free_vortex_swirl_${swirl}_${gas} PROPERTIES LABELS integration)
endforeach()

# The case drivers run the executables of the build that runs the tests (cases/common/driver_lib.sh).
get_property(_rfbTests DIRECTORY PROPERTY TESTS)
foreach(_test IN LISTS _rfbTests)
  set_property(TEST ${_test} APPEND PROPERTY ENVIRONMENT RFB_BIN=${CMAKE_BINARY_DIR}/bin RFB_MPIEXEC=${MPIEXEC_EXECUTABLE} PYTHONPATH=${PROJECT_SOURCE_DIR}/python)
endforeach()
