add_library(FlowCenterlineMeasurements STATIC
  CurveGeometry.cxx
  PathProfile.cxx
  InscribedRadius.cxx
  BranchMeasurements.cxx
  Stenosis.cxx
  CenterlineMeasurements.cxx
  PathResampling.cxx
)
target_include_directories(FlowCenterlineMeasurements PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineMeasurements
  PUBLIC FlowCenterlineCore VTK::CommonCore VTK::CommonDataModel)
set_target_properties(FlowCenterlineMeasurements PROPERTIES POSITION_INDEPENDENT_CODE ON)
