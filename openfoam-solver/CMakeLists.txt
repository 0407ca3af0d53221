# OpenFOAM side: applications built against Debian's libopenfoam (cmake/OpenFOAM.cmake).
# add_subdirectory(cfdDemFoam)   # the voidage-averaged solver, next

# Probe: headers in the build tree match the installed libraries, and a mesh can be read.
rfb_add_openfoam_application(ofVersionCheck
  SOURCES probes/ofVersionCheck.C
  INCLUDE_DIRS finiteVolume/lnInclude meshTools/lnInclude
  LIBS finiteVolume meshTools)

add_test(NAME openfoam_probe_reads_blockmesh_case_and_matches_library
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/probes/run_probe.py
          --blockmesh ${RFB_OPENFOAM_BLOCKMESH} --probe $<TARGET_FILE:ofVersionCheck>
          --case ${CMAKE_CURRENT_SOURCE_DIR}/probes/case --project-dir ${RFB_OPENFOAM_PROJECT_DIR}
          --api ${RFB_OPENFOAM_API} --cells 24 --volume 0.024)
set_tests_properties(openfoam_probe_reads_blockmesh_case_and_matches_library PROPERTIES
  LABELS integration)
