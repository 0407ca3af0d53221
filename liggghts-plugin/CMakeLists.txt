# LIGGGHTS plugin: our fix styles in a shared library, the liggghts-rfb driver.
add_library(rfbLiggghtsStyles SHARED
  style_registry.cpp
  argument_parser.cpp
  fix_rotating_frame.cpp
  fix_spray_coating.cpp
  fix_cfd_force.cpp
  fix_stability_guard.cpp
  pair_gran_paper.cpp
  per_atom_store.cpp)
target_include_directories(rfbLiggghtsStyles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rfbLiggghtsStyles PUBLIC LIGGGHTS::liggghts rfbCoupling)
# LIGGGHTS headers are C++98-era; keep their warnings out of ours.
target_compile_options(rfbLiggghtsStyles PRIVATE -Wall -Wno-unused-parameter)

# The MPI_Bcast wrapper that keeps styles alive across `clear` must live in each executable.
add_library(rfbBcastHook OBJECT mpi_bcast_hook.cpp)
target_link_libraries(rfbBcastHook PUBLIC rfbLiggghtsStyles)

add_executable(liggghts-rfb liggghts_rfb.cpp $<TARGET_OBJECTS:rfbBcastHook>)
target_link_libraries(liggghts-rfb PRIVATE rfbLiggghtsStyles)
set_target_properties(liggghts-rfb PROPERTIES ENABLE_EXPORTS ON
  BUILD_RPATH "${CMAKE_BINARY_DIR}/lib" INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS liggghts-rfb rfbLiggghtsStyles RUNTIME DESTINATION bin LIBRARY DESTINATION lib)
