# Integration tests: LIGGGHTS hosted in the test process, physics against analytic values.
add_executable(rfbLiggghtsTests
  mpi_gtest_main.cpp
  liggghts_session.cpp
  test_fix_rotating_frame.cpp
  test_fix_spray_coating.cpp
  test_fix_cfd_force.cpp
  test_contact_law.cpp
  test_restart.cpp
  test_pair_gran_paper.cpp
  test_fix_stability_guard.cpp
  test_filter_wall.cpp
  paper_contact.cpp
  $<TARGET_OBJECTS:rfbBcastHook>)
target_link_libraries(rfbLiggghtsTests PRIVATE rfbLiggghtsStyles GTest::gtest)
# The contact benchmarks include the cases' own parameter files (paper_contact.h).
target_compile_definitions(rfbLiggghtsTests PRIVATE RFB_CASES_COMMON_DIR="${PROJECT_SOURCE_DIR}/cases/common"
  RFB_PYTHON="${Python3_EXECUTABLE}")
set_target_properties(rfbLiggghtsTests PROPERTIES ENABLE_EXPORTS ON)
gtest_discover_tests(rfbLiggghtsTests PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)

# Header/library layout check (docs/dependencies.md#abi-rules): fails when libliggghts and its
# headers part.
add_executable(rfbLiggghtsAbiTest ${PROJECT_SOURCE_DIR}/tests/abi/test_liggghts_abi.cpp mpi_gtest_main.cpp)
target_link_libraries(rfbLiggghtsAbiTest PRIVATE rfbLiggghtsStyles GTest::gtest)
add_test(NAME liggghts_headers_match_library COMMAND rfbLiggghtsAbiTest)
set_tests_properties(liggghts_headers_match_library PROPERTIES LABELS unit)

# liggghts-rfb against the stock binary, serial and on two ranks.
set(RFB_TOOLS ${PROJECT_SOURCE_DIR}/tests/tools)
set(RFB_INPUTS ${PROJECT_SOURCE_DIR}/tests/inputs)
foreach(np 1 2)
  add_test(NAME liggghts_rfb_matches_stock_liggghts_np${np}
    COMMAND ${Python3_EXECUTABLE} ${RFB_TOOLS}/compare_with_stock.py --ours $<TARGET_FILE:liggghts-rfb>
            --stock ${LIGGGHTS_EXECUTABLE} --input ${RFB_INPUTS}/in.stock_pour --np ${np})
  set_tests_properties(liggghts_rfb_matches_stock_liggghts_np${np} PROPERTIES LABELS integration
    PROCESSORS ${np})
endforeach()

add_test(NAME coating_totals_np1_equal_np2
  COMMAND ${Python3_EXECUTABLE} ${RFB_TOOLS}/compare_ranks.py --binary $<TARGET_FILE:liggghts-rfb>
          --input ${RFB_INPUTS}/in.fixed_paths)
set_tests_properties(coating_totals_np1_equal_np2 PROPERTIES LABELS integration PROCESSORS 2)

# Bad input: one test per line of cases.txt, each must stop with an error naming the keyword.
file(STRINGS ${PROJECT_SOURCE_DIR}/tests/bad_input/cases.txt _bad_cases REGEX "^[a-z]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/bad_input/cases.txt)
foreach(line IN LISTS _bad_cases)
  string(REGEX MATCH "^[^|]+" name "${line}")
  add_test(NAME bad_input_${name}
    COMMAND ${Python3_EXECUTABLE} ${RFB_TOOLS}/run_bad_input.py --binary $<TARGET_FILE:liggghts-rfb>
            --cases ${PROJECT_SOURCE_DIR}/tests/bad_input/cases.txt --case ${name})
  set_tests_properties(bad_input_${name} PROPERTIES LABELS integration)
endforeach()

# The tools launch MPI runs with the build's launcher (python/rfbcoating/mpi.py).
get_property(_rfbTests DIRECTORY PROPERTY TESTS)
foreach(_test IN LISTS _rfbTests)
  set_property(TEST ${_test} APPEND PROPERTY ENVIRONMENT RFB_MPIEXEC=${MPIEXEC_EXECUTABLE} PYTHONPATH=${PROJECT_SOURCE_DIR}/python)
endforeach()
