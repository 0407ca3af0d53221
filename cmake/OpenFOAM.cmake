# OpenFOAM v1912 from Debian (docs/dependencies.md#openfoam-headers-from-the-source-package): the
# libraries of the installed libopenfoam, the headers from Debian's source package of exactly that
# version, prepared once in the build tree by scripts/fetch-openfoam-source.sh.
#
# Provides
#   OpenFOAM::OpenFOAM                    interface target: wmake's flags, OpenFOAM/lnInclude,
#                                         OSspecific/POSIX/lnInclude, -lOpenFOAM -ldl -lm
#   rfb_add_openfoam_application(NAME SOURCES ... [INCLUDE_DIRS ...] [LIBS ...])
#   rfb_add_openfoam_library(NAME SOURCES ... [INCLUDE_DIRS ...] [LIBS ...])   (shared)
#   RFB_OPENFOAM_SRC, RFB_OPENFOAM_LIBRARY_DIR, RFB_OPENFOAM_PROJECT_DIR (WM_PROJECT_DIR at run
#   time), RFB_OPENFOAM_BLOCKMESH, RFB_OPENFOAM_POSTPROCESS

# The header/library match is verified for exactly this package version.
set(RFB_OPENFOAM_PACKAGE_VERSION "1912.200626-1+b1")
set(RFB_OPENFOAM_API 1912)

find_program(RFB_DPKG_QUERY NAMES dpkg-query)
if(NOT RFB_DPKG_QUERY)
  message(FATAL_ERROR "dpkg-query not found: the OpenFOAM part builds against Debian 12's "
                      "openfoam/libopenfoam packages. Configure with -DRFB_WITH_OPENFOAM=OFF to skip it.")
endif()

function(_rfb_require_debian_package package expected)
  execute_process(COMMAND ${RFB_DPKG_QUERY} -W "-f=\${Status}|\${Version}" ${package}
                  OUTPUT_VARIABLE query RESULT_VARIABLE rc ERROR_QUIET)
  string(REGEX REPLACE "^[^|]*\\|" "" version "${query}")
  set(install_hint "Install it with\n  apt-get install openfoam=${expected} libopenfoam=${expected}\n"
                   "(scripts/setup.sh installs every package this build needs).")
  if(NOT rc EQUAL 0 OR NOT query MATCHES "^install ok installed\\|")
    message(FATAL_ERROR "Debian package ${package} is not installed; the OpenFOAM solver needs "
                        "version ${expected}. " ${install_hint})
  endif()
  if(NOT version STREQUAL expected)
    message(FATAL_ERROR "Debian package ${package} ${version} is installed, but this build needs "
                        "exactly ${expected}: the OpenFOAM headers are taken from that version's "
                        "source package and must match the libraries. " ${install_hint})
  endif()
endfunction()
_rfb_require_debian_package(libopenfoam "${RFB_OPENFOAM_PACKAGE_VERSION}")
_rfb_require_debian_package(openfoam "${RFB_OPENFOAM_PACKAGE_VERSION}")

# Where the packages put the libraries and the run-time project directory.
find_program(RFB_DPKG NAMES dpkg)
execute_process(COMMAND ${RFB_DPKG} -L libopenfoam openfoam OUTPUT_VARIABLE _rfb_of_files ERROR_QUIET)
string(REGEX MATCH "[^\n]*/libOpenFOAM\\.so\n" _rfb_of_lib "${_rfb_of_files}")
string(REGEX MATCH "[^\n]*/etc/controlDict\n" _rfb_of_etc "${_rfb_of_files}")
string(STRIP "${_rfb_of_lib}" _rfb_of_lib)
string(STRIP "${_rfb_of_etc}" _rfb_of_etc)
if(NOT _rfb_of_lib OR NOT EXISTS "${_rfb_of_lib}" OR NOT _rfb_of_etc)
  message(FATAL_ERROR "libOpenFOAM.so or etc/controlDict not found in the files of libopenfoam/openfoam "
                      "(dpkg -L): reinstall with apt-get install --reinstall openfoam libopenfoam")
endif()
get_filename_component(RFB_OPENFOAM_LIBRARY_DIR "${_rfb_of_lib}" DIRECTORY)
get_filename_component(RFB_OPENFOAM_PROJECT_DIR "${_rfb_of_etc}" DIRECTORY)
get_filename_component(RFB_OPENFOAM_PROJECT_DIR "${RFB_OPENFOAM_PROJECT_DIR}" DIRECTORY)
find_program(RFB_OPENFOAM_BLOCKMESH NAMES blockMesh PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RFB_OPENFOAM_BLOCKMESH)
  message(FATAL_ERROR "/usr/bin/blockMesh not found: apt-get install openfoam=${RFB_OPENFOAM_PACKAGE_VERSION}")
endif()
find_program(RFB_OPENFOAM_POSTPROCESS NAMES postProcess PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RFB_OPENFOAM_POSTPROCESS)
  message(FATAL_ERROR "/usr/bin/postProcess not found: apt-get install openfoam=${RFB_OPENFOAM_PACKAGE_VERSION}")
endif()

# Headers: prepared once per build tree; the stamp names the source version it holds.
set(RFB_OPENFOAM_SOURCE_TREE "${CMAKE_BINARY_DIR}/openfoam-src" CACHE PATH
    "Where scripts/fetch-openfoam-source.sh prepares the OpenFOAM headers")
string(REGEX REPLACE "\\+b[0-9]+$" "" _rfb_of_source_version "${RFB_OPENFOAM_PACKAGE_VERSION}")
set(_rfb_of_stamp "${RFB_OPENFOAM_SOURCE_TREE}/.prepared")
set(_rfb_of_stamp_text "")
if(EXISTS "${_rfb_of_stamp}")
  file(STRINGS "${_rfb_of_stamp}" _rfb_of_stamp_text LIMIT_COUNT 1)
endif()
if(NOT _rfb_of_stamp_text STREQUAL "openfoam ${_rfb_of_source_version}")
  message(STATUS "OpenFOAM headers: preparing Debian's source package openfoam ${_rfb_of_source_version} "
                 "in ${RFB_OPENFOAM_SOURCE_TREE} (download about 45 MB, once)")
  string(TIMESTAMP _rfb_of_t0 "%s")
  execute_process(COMMAND sh "${PROJECT_SOURCE_DIR}/scripts/fetch-openfoam-source.sh"
                          "${RFB_OPENFOAM_SOURCE_TREE}" "${RFB_OPENFOAM_PACKAGE_VERSION}"
                  RESULT_VARIABLE _rfb_of_rc)
  string(TIMESTAMP _rfb_of_t1 "%s")
  math(EXPR _rfb_of_seconds "${_rfb_of_t1} - ${_rfb_of_t0}")
  if(NOT _rfb_of_rc EQUAL 0)
    message(FATAL_ERROR "Preparing the OpenFOAM headers failed (messages of "
                        "scripts/fetch-openfoam-source.sh above). It needs Debian's archive once; "
                        "rerun cmake when it is reachable, or configure with -DRFB_WITH_OPENFOAM=OFF.")
  endif()
  message(STATUS "OpenFOAM headers: prepared in ${_rfb_of_seconds} s")
else()
  message(STATUS "OpenFOAM headers: ${RFB_OPENFOAM_SOURCE_TREE} (prepared earlier)")
endif()
# Deleting the tree (or its stamp) makes the next build re-run configure, which prepares it again.
set_property(DIRECTORY "${PROJECT_SOURCE_DIR}" APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_rfb_of_stamp}")
set(RFB_OPENFOAM_SRC "${RFB_OPENFOAM_SOURCE_TREE}/openfoam/src")
message(STATUS "OpenFOAM: libraries in ${RFB_OPENFOAM_LIBRARY_DIR} (Debian libopenfoam "
               "${RFB_OPENFOAM_PACKAGE_VERSION}), WM_PROJECT_DIR=${RFB_OPENFOAM_PROJECT_DIR}")

# wmake's rules for linux64GccDPInt32Opt (wmake/rules/linux64Gcc, General/Gcc, General/general).
add_library(rfbOpenFOAM INTERFACE)
add_library(OpenFOAM::OpenFOAM ALIAS rfbOpenFOAM)
target_compile_definitions(rfbOpenFOAM INTERFACE
  OPENFOAM=${RFB_OPENFOAM_API} WM_DP WM_LABEL_SIZE=32 NoRepository)
target_compile_options(rfbOpenFOAM INTERFACE
  -m64 -pthread -ftemplate-depth-100 -fPIC -O3
  -Wall -Wextra -Wold-style-cast -Wnon-virtual-dtor -Wno-unused-parameter -Wno-invalid-offsetof
  -Wno-attributes -Wno-unknown-pragmas)
target_include_directories(rfbOpenFOAM INTERFACE
  "${RFB_OPENFOAM_SRC}/OpenFOAM/lnInclude" "${RFB_OPENFOAM_SRC}/OSspecific/POSIX/lnInclude")
# Debian's libraries have no SONAME: bare -l names, or the full path ends up in DT_NEEDED.
target_link_directories(rfbOpenFOAM INTERFACE "${RFB_OPENFOAM_LIBRARY_DIR}")
target_link_options(rfbOpenFOAM INTERFACE -m64 -pthread -Wl,--add-needed -Wl,--no-as-needed)
target_link_libraries(rfbOpenFOAM INTERFACE -lOpenFOAM -ldl -lm)

# INCLUDE_DIRS as in Make/options, relative to OpenFOAM's src/ ($(LIB_SRC)) unless absolute;
# LIBS as in EXE_LIBS/LIB_LIBS, without or with the -l.
function(_rfb_openfoam_target target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "INCLUDE_DIRS;LIBS")
  set(include_dirs "")
  foreach(dir IN LISTS arg_INCLUDE_DIRS)
    if(NOT IS_ABSOLUTE "${dir}")
      set(dir "${RFB_OPENFOAM_SRC}/${dir}")
    endif()
    if(NOT IS_DIRECTORY "${dir}")
      message(FATAL_ERROR "${target}: OpenFOAM include folder ${dir} does not exist")
    endif()
    list(APPEND include_dirs "${dir}")
  endforeach()
  set(libs "")
  foreach(lib IN LISTS arg_LIBS)
    string(REGEX REPLACE "^-l" "" lib "${lib}")
    if(NOT EXISTS "${RFB_OPENFOAM_LIBRARY_DIR}/lib${lib}.so")
      message(FATAL_ERROR "${target}: lib${lib}.so is not in ${RFB_OPENFOAM_LIBRARY_DIR}")
    endif()
    list(APPEND libs "-l${lib}")
  endforeach()
  # wmake order: EXE_INC, then the target's own folder, then OpenFOAM/lnInclude, OSspecific.
  target_include_directories(${target} PRIVATE ${include_dirs} "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${target} PRIVATE ${libs} OpenFOAM::OpenFOAM)
  # OpenFOAM v1912 is C++11; the rest of the project stays C++17.
  set_target_properties(${target} PROPERTIES CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON
                                             CXX_EXTENSIONS OFF)
endfunction()

function(rfb_add_openfoam_application name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;INCLUDE_DIRS;LIBS")
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "rfb_add_openfoam_application(${name}): no SOURCES")
  endif()
  add_executable(${name} ${arg_SOURCES})
  _rfb_openfoam_target(${name} INCLUDE_DIRS ${arg_INCLUDE_DIRS} LIBS ${arg_LIBS})
endfunction()

function(rfb_add_openfoam_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;INCLUDE_DIRS;LIBS")
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "rfb_add_openfoam_library(${name}): no SOURCES")
  endif()
  add_library(${name} SHARED ${arg_SOURCES})
  _rfb_openfoam_target(${name} INCLUDE_DIRS ${arg_INCLUDE_DIRS} LIBS ${arg_LIBS})
endfunction()
