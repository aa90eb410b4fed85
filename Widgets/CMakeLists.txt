# The Qt panel (usable inside Slicer) and the standalone FlowCenterlineViewer.
# Added by the top-level CMakeLists.txt when Qt (5 or 6) and VTK::GUISupportQt exist.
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

set(_fc_widgets_classes
  qFlowCenterlineParametersWidget
  qFlowCenterlineRunner
  qFlowCenterlinePipelineRunner
  qFlowCenterlineSceneWidget
  qFlowCenterlinePanelWidget
  qFlowCenterlineMainWindow
)
set(_fc_widgets_sources "")
set(_fc_widgets_headers "")
foreach(class ${_fc_widgets_classes})
  list(APPEND _fc_widgets_sources ${class}.cxx)
  list(APPEND _fc_widgets_headers ${class}.h)
endforeach()

# FLOWCENTERLINE_WIDGETS_LIBRARY (set by the top level): standalone, a static
# library; inside Slicer, the module's shared widgets library, built by
# Slicer's macro (its moc and its export header, qFlowCenterlineWidgetsExport.h).
set(_fc_widgets ${FLOWCENTERLINE_WIDGETS_LIBRARY})
if(Slicer_DIR)
  SlicerMacroBuildModuleWidgets(
    NAME ${_fc_widgets}
    EXPORT_DIRECTIVE "Q_SLICER_MODULE_${MODULE_NAME_UPPER}_WIDGETS_EXPORT"
    SRCS ${_fc_widgets_sources} ${_fc_widgets_headers} qFlowCenterlineWidgetsExport.h
    MOC_SRCS ${_fc_widgets_headers}
    TARGET_LIBRARIES FlowCenterlinePipeline ${_fc_widgets_vtk_modules}
    )
  set_target_properties(${_fc_widgets} PROPERTIES AUTOMOC OFF) # Slicer's macro runs moc itself
  target_compile_definitions(${_fc_widgets} PUBLIC FLOWCENTERLINE_WIDGETS_SHARED)
  target_include_directories(${_fc_widgets} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
else()
  add_library(${_fc_widgets} STATIC ${_fc_widgets_sources})
  target_include_directories(${_fc_widgets} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${_fc_widgets} PUBLIC FlowCenterlinePipeline ${FLOWCENTERLINE_QT_WIDGETS_LIBRARY} ${_fc_widgets_vtk_modules})
  set_target_properties(${_fc_widgets} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
# "Detect ends" and segmentation input, where the Boundaries stage offers them.
if(EXISTS ${PROJECT_SOURCE_DIR}/Logic/Boundaries/VesselInput.h AND TARGET FlowCenterlineSegmentation)
  target_compile_definitions(${_fc_widgets} PUBLIC FLOWCENTERLINE_HAVE_VESSEL_INPUT)
endif()
# Register the OpenGL and interaction factories in whatever links the library.
vtk_module_autoinit(TARGETS ${_fc_widgets} MODULES ${_fc_widgets_vtk_modules})

add_executable(FlowCenterlineViewer Viewer/FlowCenterlineViewer.cxx)
target_link_libraries(FlowCenterlineViewer PRIVATE ${_fc_widgets})
vtk_module_autoinit(TARGETS FlowCenterlineViewer MODULES ${_fc_widgets_vtk_modules})

if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  if(TARGET ${FLOWCENTERLINE_QT_TEST_LIBRARY})
    add_subdirectory(Testing)
  endif()
endif()

# Timing figures of the panel (not tests): flowcenterline-gui-benchmark.
add_executable(flowcenterline-gui-benchmark Benchmark/FlowCenterlineGuiBenchmark.cxx)
target_link_libraries(flowcenterline-gui-benchmark PRIVATE ${_fc_widgets})
vtk_module_autoinit(TARGETS flowcenterline-gui-benchmark MODULES ${_fc_widgets_vtk_modules})
