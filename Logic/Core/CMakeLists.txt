add_library(FlowCenterlineCore STATIC
  ClosestPointOnTriangle.cxx
  Errors.cxx
  Progress.cxx
  TetFaces.cxx
  TetMesh.cxx
  CenterlineResult.cxx
  AtomicFile.cxx
  VtkXmlFile.cxx
)
target_include_directories(FlowCenterlineCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineCore PUBLIC Eigen3::Eigen PRIVATE VTK::IOXML VTK::CommonExecutionModel VTK::vtksys)
set_target_properties(FlowCenterlineCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
