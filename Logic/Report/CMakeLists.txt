# Pictures and the HTML report of an extract output folder (off-screen VTK).
# Only where VTK was found with its rendering modules.
if(NOT TARGET VTK::RenderingOpenGL2 OR NOT TARGET VTK::ChartsCore OR NOT TARGET VTK::ViewsContext2D
   OR NOT TARGET VTK::IOImage OR NOT TARGET VTK::RenderingFreeType OR NOT TARGET VTK::InteractionStyle)
  return()
endif()
add_library(FlowCenterlineReport STATIC
  ReportRendering.cxx
  ReportPage.cxx
)
target_include_directories(FlowCenterlineReport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineReport
  PUBLIC FlowCenterlineCore FlowCenterlineMeasurements FlowCenterlineOutput VTK::CommonCore VTK::CommonDataModel
  PRIVATE FlowCenterlineSurface
  PRIVATE VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources VTK::IOXML VTK::IOImage VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingAnnotation VTK::RenderingContext2D
  VTK::RenderingContextOpenGL2 VTK::ChartsCore VTK::ViewsContext2D VTK::InteractionStyle)
set_target_properties(FlowCenterlineReport PROPERTIES POSITION_INDEPENDENT_CODE ON)
