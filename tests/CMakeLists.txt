# Unit tests of the engine-neutral core: milliseconds, no engine.
add_executable(rfbUnitTests
  unit/test_rotating_frame.cpp
  unit/test_spray_cone.cpp
  unit/test_coating_statistics.cpp
  unit/test_drag_laws.cpp
  unit/test_voidage.cpp)
target_link_libraries(rfbUnitTests PRIVATE rfbCoupling GTest::gtest GTest::gtest_main)
gtest_discover_tests(rfbUnitTests PROPERTIES LABELS unit)

if(RFB_WITH_LIGGGHTS)
  add_subdirectory(integration)
endif()
