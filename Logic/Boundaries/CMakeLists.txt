add_library(FlowCenterlineBoundaries STATIC
  BoundaryCutter.cxx
  CapTriangulator.cxx
  ModelFaces.cxx
  FlatEnd.cxx
  PlaneCut.cxx
  RimCleanup.cxx
  RimTrim.cxx
  TriangleMesh.cxx
  VesselEnds.cxx
  VesselInput.cxx
  VesselTip.cxx
  WallHoles.cxx
)
target_include_directories(FlowCenterlineBoundaries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineBoundaries
  PUBLIC FlowCenterlineCore FlowCenterlineSurface FlowCenterlineSegmentation VTK::CommonCore VTK::CommonDataModel)
set_target_properties(FlowCenterlineBoundaries PROPERTIES POSITION_INDEPENDENT_CODE ON)
