find_package(Threads REQUIRED) # the momentum components and the two factors run on two threads
add_library(FlowCenterlineFlow STATIC
  DualMeshOperators.cxx
  FlowBoundaryConditions.cxx
  FlowSolver.cxx
  FlowFieldWriter.cxx
)
target_include_directories(FlowCenterlineFlow PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineFlow PUBLIC FlowCenterlineCore PRIVATE VTK::CommonDataModel VTK::IOXML Threads::Threads)
set_target_properties(FlowCenterlineFlow PROPERTIES POSITION_INDEPENDENT_CODE ON)
