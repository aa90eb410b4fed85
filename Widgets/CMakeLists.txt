# The Qt panel (usable inside Slicer) and the standalone FlowCenterlineViewer.
# Added by the top-level CMakeLists.txt when Qt5 and VTK::GUISupportQt exist.
set(CMAKE_AUTOMOC ON)

set(_fc_widgets_vtk_modules
  VTK::GUISupportQt VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingFreeType VTK::FiltersCore VTK::FiltersSources VTK::IOImage)
foreach(_module ${_fc_widgets_vtk_modules})
  if(NOT TARGET ${_module})
    message(STATUS "FlowCenterline widgets: ${_module} missing, viewer not built")
    return()
  endif()
endforeach()

add_library(FlowCenterlineWidgets STATIC
  qFlowCenterlineParametersWidget.cxx
  qFlowCenterlinePipelineRunner.cxx
  qFlowCenterlineSceneWidget.cxx
  qFlowCenterlinePanelWidget.cxx
  qFlowCenterlineMainWindow.cxx
)
target_include_directories(FlowCenterlineWidgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineWidgets PUBLIC
  FlowCenterlinePipeline Qt5::Widgets ${_fc_widgets_vtk_modules})
set_target_properties(FlowCenterlineWidgets PROPERTIES POSITION_INDEPENDENT_CODE ON)
# "Detect ends" and segmentation input, where the Boundaries stage offers them.
if(EXISTS ${PROJECT_SOURCE_DIR}/Logic/Boundaries/VesselInput.h AND TARGET FlowCenterlineSegmentation)
  target_compile_definitions(FlowCenterlineWidgets PUBLIC FLOWCENTERLINE_HAVE_VESSEL_INPUT)
endif()
# Register the OpenGL and interaction factories in whatever links the library.
vtk_module_autoinit(TARGETS FlowCenterlineWidgets MODULES ${_fc_widgets_vtk_modules})

add_executable(FlowCenterlineViewer Viewer/FlowCenterlineViewer.cxx)
target_link_libraries(FlowCenterlineViewer PRIVATE FlowCenterlineWidgets)
vtk_module_autoinit(TARGETS FlowCenterlineViewer MODULES ${_fc_widgets_vtk_modules})

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  if(TARGET Qt5::Test)
    add_subdirectory(Testing)
  endif()
endif()
