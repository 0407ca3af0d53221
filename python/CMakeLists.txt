# The rfbcoating package's command-line tools as small wrappers in the build's bin/
# (docs/results-format.md): /usr/bin/python3 -m <module> with PYTHONPATH at this tree's python/,
# so build/bin/rfb-compare works without scripts/setup.sh's rfbcoating.pth.
foreach(_tool "rfb-compare;rfbcoating.compare" "rfb-import;rfbcoating.importers")
  list(GET _tool 0 TOOL)
  list(GET _tool 1 MODULE)
  set(SOURCE_DIR ${PROJECT_SOURCE_DIR})
  set(PYTHON ${Python3_EXECUTABLE})
  configure_file(tool.sh.in ${CMAKE_BINARY_DIR}/bin/${TOOL} @ONLY
    FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
endforeach()

# Unit tests of the package (tests/python): the format's round trip and bad inputs, figures
# written whole, the coating statistics against hand values, the importers, the lattice of the
# initial beds, the turning bed's load, the MPI launcher, the coupled run's numbers and the
# drivers' check of a cached u_mf, the logged run of the checks, taking a run back to its
# checkpoint (--resume), a trend against the seed spread, the work-precision study's choice of the
# presets, the FB post-processing's first-entry windows, the FB comparison's spread tolerances and
# e-folding times, u_mf(ramp)'s mean over several beds, the FB summary's cost of a run made in
# pieces;
# rfb-compare through the build's wrapper.
foreach(_test "rfbcoating_results_round_trip_bad_inputs_and_whole_figures;test_results.py"
              "rfbcoating_coating_statistics_match_hand_values;test_coating.py"
              "rfb_import_dumps_and_mapped_csv_match_their_samples;test_importers.py"
              "rfbcoating_lattice_layers_and_closest_centres_match_all_pairs;test_lattice.py"
              "rfbcoating_turning_bed_load_matches_hand_values;test_bed_load.py"
              "rfbcoating_mpi_command_and_rank_counts;test_mpi.py"
              "rfbcoating_coupled_case_numbers_and_the_umf_cache_check;test_runs.py"
              "rfbcoating_logged_run_keeps_output_and_stops_on_failure;test_testing.py"
              "rfbcoating_checkpoint_takes_a_run_back_to_its_checkpoint;test_checkpoint.py"
              "rfbcoating_trend_holds_only_beyond_the_seed_spread;test_trends.py"
              "work_precision_presets_follow_the_study_rule;test_work_precision_presets.py"
              "fb_post_first_entry_windows_match_a_hand_made_run;test_fb_post_windows.py"
              "fb_compare_spread_tolerances_and_efolding_match_hand_values;test_fb_compare_tail.py"
              "umf_ramp_mean_over_beds_matches_hand_values;test_umf_ramp_seeds.py"
              "fb_summary_cost_sums_the_pieces_of_a_continued_run;test_fb_solver_cost.py"
              "rfbcoating_stops_a_script_of_another_checkout;test_checkout.py")
  list(GET _test 0 _name)
  list(GET _test 1 _file)
  add_test(NAME ${_name} COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/python/${_file})
endforeach()
add_test(NAME rfb_compare_self_zero_scaled_cv_fails_bad_inputs_exit_2
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/python/test_compare.py --compare ${CMAKE_BINARY_DIR}/bin/rfb-compare)
set_tests_properties(rfbcoating_results_round_trip_bad_inputs_and_whole_figures rfbcoating_coating_statistics_match_hand_values
                     rfb_import_dumps_and_mapped_csv_match_their_samples
                     rfbcoating_lattice_layers_and_closest_centres_match_all_pairs
                     rfbcoating_turning_bed_load_matches_hand_values rfbcoating_mpi_command_and_rank_counts
                     rfbcoating_coupled_case_numbers_and_the_umf_cache_check rfbcoating_logged_run_keeps_output_and_stops_on_failure
                     rfbcoating_checkpoint_takes_a_run_back_to_its_checkpoint
                     rfbcoating_trend_holds_only_beyond_the_seed_spread
                     work_precision_presets_follow_the_study_rule
                     fb_post_first_entry_windows_match_a_hand_made_run
                     fb_compare_spread_tolerances_and_efolding_match_hand_values
                     umf_ramp_mean_over_beds_matches_hand_values fb_summary_cost_sums_the_pieces_of_a_continued_run
                     rfb_compare_self_zero_scaled_cv_fails_bad_inputs_exit_2 PROPERTIES LABELS unit
                     ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/python)
