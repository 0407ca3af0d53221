# One build for the whole project: engine-neutral core, LIGGGHTS plugin, (next) OpenFOAM solver.
cmake_minimum_required(VERSION 3.18)
project(rfbCoating VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(RFB_WITH_LIGGGHTS "Build the LIGGGHTS plugin (needs Debian's libliggghts-dev)" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer on our code (docs/sanitizers.md): a separate build
# folder, e.g. cmake -S . -B build-asan -DRFB_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
option(RFB_SANITIZE "Build with -fsanitize=address,undefined (our code; Debian's libraries are not instrumented)" OFF)
if(RFB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies: every failure names the Debian package that provides the missing piece
find_package(MPI COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "MPI (C++) not found: install Debian's Open MPI with\n"
                      "  apt-get install openmpi-bin libopenmpi-dev\n"
                      "or run scripts/setup.sh, which installs everything this build needs.")
endif()

find_package(GTest)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "GoogleTest not found: apt-get install libgtest-dev")
endif()

if(RFB_WITH_LIGGGHTS)
  find_path(LIGGGHTS_INCLUDE_DIR NAMES lammps.h fix.h PATHS /usr/include/liggghts NO_DEFAULT_PATH)
  find_library(LIGGGHTS_LIBRARY NAMES liggghts)
  find_program(LIGGGHTS_EXECUTABLE NAMES liggghts)
  if(NOT LIGGGHTS_INCLUDE_DIR OR NOT EXISTS "${LIGGGHTS_INCLUDE_DIR}/modify.h")
    message(FATAL_ERROR "LIGGGHTS headers not found in /usr/include/liggghts: apt-get install libliggghts-dev")
  endif()
  if(NOT LIGGGHTS_LIBRARY)
    message(FATAL_ERROR "libliggghts not found: apt-get install libliggghts-dev")
  endif()
  if(NOT LIGGGHTS_EXECUTABLE)
    message(FATAL_ERROR "/usr/bin/liggghts not found (the stock binary the tests compare against): "
                        "apt-get install liggghts")
  endif()
  execute_process(COMMAND dpkg-query -W "-f=\${Version}" libliggghts-dev
                  OUTPUT_VARIABLE LIGGGHTS_PACKAGE_VERSION ERROR_QUIET)
  if(LIGGGHTS_PACKAGE_VERSION AND NOT LIGGGHTS_PACKAGE_VERSION MATCHES "^3\\.8\\.")
    message(FATAL_ERROR "libliggghts-dev ${LIGGGHTS_PACKAGE_VERSION} installed; this build is made "
                        "for Debian 12's LIGGGHTS 3.8 (its class layouts are checked by a test)")
  endif()
  message(STATUS "LIGGGHTS: ${LIGGGHTS_LIBRARY} (Debian package ${LIGGGHTS_PACKAGE_VERSION})")
  add_library(LIGGGHTS::liggghts UNKNOWN IMPORTED)
  # No defines on purpose: the Debian library was built without SUPERQUADRIC/NONSPHERICAL flags.
  set_target_properties(LIGGGHTS::liggghts PROPERTIES
    IMPORTED_LOCATION "${LIGGGHTS_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LIGGGHTS_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
endif()

# Debian's python3 (with Debian's numpy/matplotlib), not whatever python3 is first on PATH.
find_program(Python3_EXECUTABLE NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT Python3_EXECUTABLE)
  message(FATAL_ERROR "Debian's /usr/bin/python3 not found: apt-get install python3 python3-numpy python3-matplotlib")
endif()

enable_testing()
include(GoogleTest)

add_subdirectory(coupling)
if(RFB_WITH_LIGGGHTS)
  add_subdirectory(liggghts-plugin)
endif()
add_subdirectory(tests)
add_subdirectory(python)  # rfbcoating's tools (rfb-compare, rfb-import) and its unit tests
option(RFB_WITH_OPENFOAM "Build the OpenFOAM solver (needs Debian's openfoam/libopenfoam; fetches their source package once)" ON)
if(RFB_WITH_OPENFOAM)
  include(cmake/OpenFOAM.cmake)
  add_subdirectory(openfoam-solver)
endif()
