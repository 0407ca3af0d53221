# Integration tests: LIGGGHTS hosted in the test process, physics against analytic values.
add_executable(rfbLiggghtsTests
  mpi_gtest_main.cpp
  liggghts_session.cpp
  test_fix_rotating_frame.cpp
  test_fix_spray_coating.cpp
  test_contact_law.cpp
  test_restart.cpp
  $<TARGET_OBJECTS:rfbBcastHook>)
target_link_libraries(rfbLiggghtsTests PRIVATE rfbLiggghtsStyles GTest::gtest)
set_target_properties(rfbLiggghtsTests PROPERTIES ENABLE_EXPORTS ON)
gtest_discover_tests(rfbLiggghtsTests PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)
