add_library(FlowCenterlineSurface STATIC
  SurfaceReader.cxx
  SurfaceCheck.cxx
  SurfaceComponents.cxx
)
target_include_directories(FlowCenterlineSurface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineSurface
  PUBLIC FlowCenterlineCore VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::CommonExecutionModel VTK::FiltersCore VTK::IOGeometry VTK::IOPLY VTK::IOXML)
set_target_properties(FlowCenterlineSurface PROPERTIES POSITION_INDEPENDENT_CODE ON)
