add_library(FlowCenterlineOutput STATIC
  Json.cxx
  TextFile.cxx
  Csv.cxx
  CenterlinePolyData.cxx
  Markups.cxx
  MarkupsFcsv.cxx
  TreeJson.cxx
  MeasurementsTable.cxx
  MeasurementsCsv.cxx
  Summary.cxx
  CenterlineOutputs.cxx
  CenterlineReader.cxx
  PathExport.cxx
  IsobarOutput.cxx
)
target_include_directories(FlowCenterlineOutput PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineOutput
  PUBLIC FlowCenterlineCore FlowCenterlineMeasurements FlowCenterlineIsobars VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::IOXML VTK::vtksys)
set_target_properties(FlowCenterlineOutput PROPERTIES POSITION_INDEPENDENT_CODE ON)
