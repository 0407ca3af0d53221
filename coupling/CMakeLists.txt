# Engine-neutral physics kernels: no OpenFOAM or LIGGGHTS header may be included here.
add_library(rfbCoupling STATIC
  RotatingFrame.cpp
  AxialBasis.cpp
  SprayCone.cpp
  SprayShadow.cpp
  CoatingStatistics.cpp
  DragLaws.cpp
  StructuredGrid.cpp
  Voidage.cpp
  VoidageSmoother.cpp
  MinimumFluidization.cpp
  BedExpansion.cpp
  ParticleRouter.cpp
  MomentumExchange.cpp
  SeriesFile.cpp
  StabilityLimits.cpp)
target_include_directories(rfbCoupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# MPI is not an engine: the router moves particle records between ranks.
target_link_libraries(rfbCoupling PUBLIC MPI::MPI_CXX)
target_compile_options(rfbCoupling PRIVATE -Wall -Wextra)

add_executable(rfb-umf tools/rfb_umf.cpp)
target_link_libraries(rfb-umf PRIVATE rfbCoupling)

# rfb-umf: the paper's numbers at 10 G (Wen & Yu 2.77755 m/s; packed annulus 2.25977 m/s, see
# tests/unit/test_bed_expansion.cpp) and a clear error for a bad option.
# exit status and message both checked (tests/tools/expect_output.py)
add_test(NAME rfb_umf_prints_the_paper_u0
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/expect_output.py --status ok
          --match "u_mf = 2\\.25977 m/s \\(annulus" --match "u0 = 1\\.8 u_mf = 4\\.99959 m/s"
          -- $<TARGET_FILE:rfb-umf> --G 10 --multiple 1.8)
set_tests_properties(rfb_umf_prints_the_paper_u0 PROPERTIES LABELS unit)
add_test(NAME rfb_umf_rejects_an_unknown_definition
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/tools/expect_output.py --status error
          --match "option --umf expects wenyu or annulus, got 'bogus'" -- $<TARGET_FILE:rfb-umf> --umf bogus)
set_tests_properties(rfb_umf_rejects_an_unknown_definition PROPERTIES LABELS unit)
