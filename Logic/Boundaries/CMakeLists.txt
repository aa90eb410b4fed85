add_library(FlowCenterlineBoundaries STATIC
  BoundaryCutter.cxx
  CapTriangulator.cxx
  PlaneCut.cxx
  RimCleanup.cxx
  TriangleMesh.cxx
)
target_include_directories(FlowCenterlineBoundaries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineBoundaries
  PUBLIC FlowCenterlineCore FlowCenterlineSurface VTK::CommonCore VTK::CommonDataModel)
set_target_properties(FlowCenterlineBoundaries PROPERTIES POSITION_INDEPENDENT_CODE ON)
