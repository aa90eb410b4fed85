add_library(FlowCenterlineSegmentation STATIC
  SegmentationHeader.cxx
  BinaryLabelmap.cxx
  LabelmapReader.cxx
  ItkVolumeReader.cxx
  LabelmapSurface.cxx
)
target_include_directories(FlowCenterlineSegmentation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineSegmentation
  PUBLIC FlowCenterlineCore VTK::CommonCore VTK::CommonDataModel
  PRIVATE FlowCenterlineSurface VTK::CommonExecutionModel VTK::FiltersCore VTK::FiltersGeneral ${ITK_LIBRARIES})
set_target_properties(FlowCenterlineSegmentation PROPERTIES POSITION_INDEPENDENT_CODE ON)
