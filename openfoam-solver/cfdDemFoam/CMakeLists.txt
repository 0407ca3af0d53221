# cfdDemFoam: the voidage-averaged gas solver hosting LIGGGHTS.
rfb_add_openfoam_application(cfdDemFoam
  SOURCES cfdDemFoam.C CfdDemCoupling.C CfdDemCouplingGrid.C CfdDemCouplingParticles.C CfdDemCouplingExchange.C
          DemCheckpoints.C FloatingPointReport.C GasCourantNumber.C LiggghtsHost.C
  INCLUDE_DIRS finiteVolume/lnInclude meshTools/lnInclude
  LIBS finiteVolume meshTools)
target_sources(cfdDemFoam PRIVATE $<TARGET_OBJECTS:rfbBcastHook>)
target_link_libraries(cfdDemFoam PRIVATE rfbCoupling rfbLiggghtsStyles)
set_target_properties(cfdDemFoam PROPERTIES ENABLE_EXPORTS ON BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
