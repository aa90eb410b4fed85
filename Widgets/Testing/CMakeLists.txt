# QtTest acceptance tests of the panel and the viewer (issue 5). They need a
# display with OpenGL: under xvfb-run when it is installed, else Qt's
# offscreen platform (which works only where it offers OpenGL).
add_executable(qFlowCenterlineWidgetsTest qFlowCenterlineWidgetsTest.cxx)
target_link_libraries(qFlowCenterlineWidgetsTest PRIVATE ${FLOWCENTERLINE_WIDGETS_LIBRARY} ${FLOWCENTERLINE_QT_TEST_LIBRARY})
vtk_module_autoinit(TARGETS qFlowCenterlineWidgetsTest MODULES ${_fc_widgets_vtk_modules})
set(_fc_widgets_test_output ${CMAKE_CURRENT_BINARY_DIR}/Output)
file(MAKE_DIRECTORY ${_fc_widgets_test_output})
target_compile_definitions(qFlowCenterlineWidgetsTest PRIVATE
  FLOWCENTERLINE_VIEWER_EXECUTABLE="$<TARGET_FILE:FlowCenterlineViewer>"
  FLOWCENTERLINE_TEST_OUTPUT_DIR="${_fc_widgets_test_output}")
add_dependencies(qFlowCenterlineWidgetsTest FlowCenterlineViewer)

find_program(FLOWCENTERLINE_XVFB_RUN xvfb-run)
if(FLOWCENTERLINE_XVFB_RUN)
  add_test(NAME qFlowCenterlineWidgetsTest
    COMMAND ${FLOWCENTERLINE_XVFB_RUN} -a -s "-screen 0 1600x1000x24"
      $<TARGET_FILE:qFlowCenterlineWidgetsTest>)
  set_tests_properties(qFlowCenterlineWidgetsTest PROPERTIES RESOURCE_LOCK XvfbDisplay) # see Testing/Cxx/Report
else()
  add_test(NAME qFlowCenterlineWidgetsTest COMMAND qFlowCenterlineWidgetsTest)
  set_tests_properties(qFlowCenterlineWidgetsTest PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen)
endif()
set_tests_properties(qFlowCenterlineWidgetsTest PROPERTIES TIMEOUT 900 LABELS "Widgets")
