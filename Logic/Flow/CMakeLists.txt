find_package(Threads REQUIRED) # factors and the stabilisation term run on a second thread
add_library(FlowCenterlineFlow STATIC
  DualMeshOperators.cxx
  FlowBoundaryConditions.cxx
  FlowSolver.cxx
  LocalVesselRadius.cxx
  MomentumSolver.cxx
  PressurePreconditioner.cxx
  SchurComplement.cxx
  FlowFieldWriter.cxx
  FlowFieldReader.cxx
)
target_include_directories(FlowCenterlineFlow PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineFlow PUBLIC FlowCenterlineCore PRIVATE VTK::CommonDataModel VTK::IOXML Threads::Threads)
set_target_properties(FlowCenterlineFlow PROPERTIES POSITION_INDEPENDENT_CODE ON)
