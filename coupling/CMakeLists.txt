# Engine-neutral physics kernels: no OpenFOAM or LIGGGHTS header may be included here.
add_library(rfbCoupling STATIC
  RotatingFrame.cpp
  SprayCone.cpp
  SprayShadow.cpp
  CoatingStatistics.cpp
  DragLaws.cpp
  StructuredGrid.cpp
  Voidage.cpp
  MinimumFluidization.cpp
  BedExpansion.cpp
  ParticleRouter.cpp
  MomentumExchange.cpp)
target_include_directories(rfbCoupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# MPI is not an engine: the router moves particle records between ranks.
target_link_libraries(rfbCoupling PUBLIC MPI::MPI_CXX)
target_compile_options(rfbCoupling PRIVATE -Wall -Wextra)

add_executable(rfb-umf tools/rfb_umf.cpp)
target_link_libraries(rfb-umf PRIVATE rfbCoupling)

# rfb-umf: the paper's numbers at 10 G (Wen & Yu 2.77755 m/s; packed annulus 2.25977 m/s, see
# tests/unit/test_bed_expansion.cpp) and a clear error for a bad option.
add_test(NAME rfb_umf_prints_the_paper_u0 COMMAND rfb-umf --G 10 --multiple 1.8)
set_tests_properties(rfb_umf_prints_the_paper_u0 PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "u_mf = 2\\.25977 m/s \\(annulus.*u0 = 1\\.8 u_mf = 4\\.99959 m/s")
add_test(NAME rfb_umf_rejects_an_unknown_definition COMMAND rfb-umf --umf bogus)
set_tests_properties(rfb_umf_rejects_an_unknown_definition PROPERTIES LABELS unit WILL_FAIL TRUE)
