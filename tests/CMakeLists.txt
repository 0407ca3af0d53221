# Unit tests of the engine-neutral core: milliseconds, no engine.
add_executable(rfbUnitTests
  unit/test_rotating_frame.cpp
  unit/test_axial_basis.cpp
  unit/test_spray_cone.cpp
  unit/test_coating_statistics.cpp
  unit/test_drag_laws.cpp
  unit/test_voidage.cpp
  unit/test_bed_expansion.cpp
  unit/test_series_file.cpp
  unit/test_voidage_smoother.cpp
  unit/test_stability_limits.cpp)
target_link_libraries(rfbUnitTests PRIVATE rfbCoupling GTest::gtest GTest::gtest_main)
gtest_discover_tests(rfbUnitTests PROPERTIES LABELS unit)
# the paper's circulation estimator (rfbcoating.circulation) against hand-built series
add_test(NAME circulation_estimator_matches_hand_built_series
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/test_circulation_estimator.py)
set_tests_properties(circulation_estimator_matches_hand_built_series PROPERTIES LABELS unit)
# the coupled drivers refuse bad option values before they run anything
add_test(NAME case_drivers_refuse_bad_options
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/driver_bad_options.py)
set_tests_properties(case_drivers_refuse_bad_options PROPERTIES LABELS integration)

if(RFB_WITH_LIGGGHTS)
  add_subdirectory(integration)
endif()

# Rank-crossing kernels: the same test on 1 and 2 ranks, with the build's MPI launcher (FindMPI);
# the test's main fails unless it got the ranks asked for (--expected-ranks).
add_executable(rfbMpiUnitTests unit/test_particle_router.cpp integration/mpi_gtest_main.cpp)
target_link_libraries(rfbMpiUnitTests PRIVATE rfbCoupling GTest::gtest)
set(RFB_MPIEXEC_FLAGS "")
execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE _mpiexecVersion ERROR_VARIABLE _mpiexecVersion)
if(_mpiexecVersion MATCHES "Open MPI|OpenRTE")
  set(RFB_MPIEXEC_FLAGS --allow-run-as-root)  # Open MPI's, needed as root (docs/dependencies.md#runtime-quirks)
endif()
foreach(np 1 2)
  add_test(NAME particle_router_and_voidage_np${np}
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${RFB_MPIEXEC_FLAGS} ${MPIEXEC_PREFLAGS}
            $<TARGET_FILE:rfbMpiUnitTests> ${MPIEXEC_POSTFLAGS} --expected-ranks=${np})
  set_tests_properties(particle_router_and_voidage_np${np} PROPERTIES LABELS unit PROCESSORS ${np})
endforeach()

# Slow validation (not in CI): frame equivalence of the reduced DEM bed, rotating vs lab frame,
# radial solid-fraction profile and inner bed radius within 2 % (a few minutes per frame).
add_test(NAME rfb_dem_lab_and_rotating_frames_agree
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/rfb_dem_frame_equivalence.py)
set_tests_properties(rfb_dem_lab_and_rotating_frames_agree PROPERTIES LABELS validation TIMEOUT 3600)
# the same with the lab frame's vessel as the exact turning cylinder (fix wall/gran/turning)
add_test(NAME rfb_dem_lab_primitive_and_rotating_frames_agree
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/rfb_dem_frame_equivalence.py --lab-walls primitive
          --work ${CMAKE_BINARY_DIR}/validation/frame-equivalence-primitive)
set_tests_properties(rfb_dem_lab_primitive_and_rotating_frames_agree PROPERTIES LABELS validation TIMEOUT 3600)

# Slow validation (not in CI): u_mf from a simulated pressure ramp on the reduced coupled RFB
# against the packed annulus' Ergun value (within 5 %), plateau at the bed's weight (15 %).
add_test(NAME rfb_umf_from_pressure_ramp_matches_packed_annulus
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/rfb_umf_ramp.py --check
          --run-dir ${CMAKE_BINARY_DIR}/validation/rfb_umf_ramp)
set_tests_properties(rfb_umf_from_pressure_ramp_matches_packed_annulus PROPERTIES LABELS validation TIMEOUT 3600)

# The voidage kernels against the exact cell voidage of a bed spun up 0.1 s, on the cases' radial
# grid: divided nearer the exact one than centre, the solid kept (validation/voidage_kernels.py).
add_test(NAME voidage_kernels_against_the_exact_cell_voidage
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/voidage_kernels.py --quick)
set_tests_properties(voidage_kernels_against_the_exact_cell_voidage PROPERTIES LABELS validation TIMEOUT 900)

# The frozen packed annulus against Ergun on the cases' grid, centre and divided, unsmoothed and
# smoothed over 2 mm: every run ends, and smoothing lowers the ratio (validation/packed_annulus_ergun.py).
add_test(NAME packed_annulus_smoothing_lowers_the_ergun_ratio
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/packed_annulus_ergun.py --quick)
set_tests_properties(packed_annulus_smoothing_lowers_the_ergun_ratio PROPERTIES LABELS validation TIMEOUT 900)

# The paper's figures (validation/paper/) and the table of their operating points: quick mode,
# 0.6 s runs that check the pipeline end to end (runs, readers, plots, results); the trends are
# asserted by the full runs only. Fig. 9 runs two seeds per velocity, so that the seed runs and the
# trend against their spread are exercised.
foreach(figure fig06_07_12_pictures fig08_normal_probability fig09_cv_gas_velocity fig10_cv_G fig11_circulation_G fig13_fb_against_rfb slice_against_full cone_height
        operating_points)
  set(_seeds "")
  if(figure STREQUAL "fig09_cv_gas_velocity")
    set(_seeds --seeds 2)
  endif()
  add_test(NAME paper_${figure}_quick
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/paper/${figure}.py --quick ${_seeds})
  set_tests_properties(paper_${figure}_quick PROPERTIES LABELS validation TIMEOUT 1800 RUN_SERIAL TRUE)
endforeach()
# the pictures need VTK for Python (python3-paraview or python3-vtk9) and xvfb (RFB_VALIDATION=1 scripts/setup.sh): skipped without them
set_tests_properties(paper_fig06_07_12_pictures_quick PROPERTIES SKIP_RETURN_CODE 77)
# The ParaView state of a run renders the view of Figs. 6/7 headless (skipped without ParaView).
add_test(NAME paraview_state_renders_the_bed_quick
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/paraview_state.py)
set_tests_properties(paraview_state_renders_the_bed_quick PROPERTIES LABELS validation TIMEOUT 1800 RUN_SERIAL TRUE
  SKIP_RETURN_CODE 77)
# Lab against rotating frame and 2 ranks against 1 with rfb-compare, tolerances from the seed
# spread (validation/paper/coupled_compare.py); quick: the pipeline only, the full run asserts.
add_test(NAME coupled_compare_frames_and_ranks_pipeline_quick
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/paper/coupled_compare.py --quick)
set_tests_properties(coupled_compare_frames_and_ranks_pipeline_quick PROPERTIES LABELS validation TIMEOUT 3600 RUN_SERIAL TRUE)
# (the pipeline only: the quick runs are too short to assert the frames agree; the full run asserts)
add_test(NAME coupled_frame_equivalence_pipeline_quick
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/coupled_frame_equivalence.py --quick)
set_tests_properties(coupled_frame_equivalence_pipeline_quick PROPERTIES LABELS validation TIMEOUT 3600 RUN_SERIAL TRUE)
# the bag filter's wall: the default primitive (fix wall/gran/turning) against the turned mesh
add_test(NAME filter_wall_effect_pipeline_quick
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/filter_wall_effect.py --quick)
set_tests_properties(filter_wall_effect_pipeline_quick PROPERTIES LABELS validation TIMEOUT 3600 RUN_SERIAL TRUE)
# the same with the divided voidage in both frames and the seed runs (--voidage divided)
add_test(NAME coupled_frame_equivalence_divided_pipeline_quick
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/coupled_frame_equivalence.py --voidage divided --quick)
set_tests_properties(coupled_frame_equivalence_divided_pipeline_quick PROPERTIES LABELS validation TIMEOUT 3600 RUN_SERIAL TRUE)
# the coupled lab frame with the exact turning cylinder (--lab-walls primitive: its own spin-up)
add_test(NAME coupled_frame_equivalence_lab_primitive_pipeline_quick
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/coupled_frame_equivalence.py --lab-walls primitive --quick)
set_tests_properties(coupled_frame_equivalence_lab_primitive_pipeline_quick PROPERTIES LABELS validation TIMEOUT 3600 RUN_SERIAL TRUE)
# Ours against stock DPMFoam on the FB slice (validation/fb_dpmfoam_compare.py); quick: 40-step runs
# of both, post-processing and rfb-compare (the pipeline only; the committed full run is the result).
add_test(NAME fb_dpmfoam_compare_pipeline_quick
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/fb_dpmfoam_compare.py --quick)
set_tests_properties(fb_dpmfoam_compare_pipeline_quick PROPERTIES LABELS validation TIMEOUT 900 RUN_SERIAL TRUE)

# The stability map (validation/stability_map.py); quick: three 0.02 s runs: the paper's point is
# stable, dt = 0.4 T_d is not, and the stability guard in stop mode stops it with its message.
add_test(NAME stability_map_quick
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/stability_map.py --quick)
set_tests_properties(stability_map_quick PROPERTIES LABELS validation TIMEOUT 900 RUN_SERIAL TRUE)

# The work-precision study (validation/work_precision.py); quick: the reference on one bed and the
# paper's point for 0.5 s: runs, errors, fronts and plots end to end (not asserted).
add_test(NAME work_precision_pipeline_quick
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/work_precision.py --quick)
set_tests_properties(work_precision_pipeline_quick PROPERTIES LABELS validation TIMEOUT 1800 RUN_SERIAL TRUE)

# Cv beyond the simulated time (validation/cv_prediction.py); quick: each committed 5 s run of
# Fig. 9 at 1.8 u_mf predicted from its own first 1.5 s, the band from their spread, the beds' mean
# prediction against their mean (no run).
add_test(NAME cv_prediction_from_a_short_run_quick
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/cv_prediction.py --quick)
set_tests_properties(cv_prediction_from_a_short_run_quick PROPERTIES LABELS validation TIMEOUT 600)
# The same check in the default suite: it reads only committed results (1 s, no run), and the
# validation label is not in CI, where a failure of it went unseen (2026-12-25).
add_test(NAME cv_prediction_of_the_committed_runs
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/cv_prediction.py --quick)
set_tests_properties(cv_prediction_of_the_committed_runs PROPERTIES TIMEOUT 120)

# The guards' cost per step in instructions (validation/guard_overhead.py, valgrind callgrind):
# each below 1 % of a CFD step; quick: 4 and 8 CFD steps.
add_test(NAME guard_overhead_below_one_percent_quick
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/guard_overhead.py --quick)
set_tests_properties(guard_overhead_below_one_percent_quick PROPERTIES LABELS validation TIMEOUT 1800 RUN_SERIAL TRUE)

# DEM benchmarks (docs/verification-dem.md): the contact-law and frame benchmark gtests rerun with
# CSV output and plotted; quick mode (coarser incidence sweep) into the build folder.
if(TARGET rfbLiggghtsTests)
  add_test(NAME dem_benchmarks_quick
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/validation/dem_benchmarks.py --quick
            --tests $<TARGET_FILE:rfbLiggghtsTests>)
  set_tests_properties(dem_benchmarks_quick PROPERTIES LABELS validation TIMEOUT 600)
endif()

# The case drivers run the executables of the build that runs the tests (cases/common/driver_lib.sh),
# drivers and tools its MPI launcher (python/rfbcoating/mpi.py).
get_property(_rfbTests DIRECTORY PROPERTY TESTS)
foreach(_test IN LISTS _rfbTests)
  set_property(TEST ${_test} APPEND PROPERTY ENVIRONMENT RFB_BIN=${CMAKE_BINARY_DIR}/bin RFB_MPIEXEC=${MPIEXEC_EXECUTABLE} PYTHONPATH=${PROJECT_SOURCE_DIR}/python)
endforeach()
