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
