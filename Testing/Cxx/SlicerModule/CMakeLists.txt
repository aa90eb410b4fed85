# The Slicer module's tests, registered as Slicer's own modules register them
# (only with -DSlicer_DIR). The generic module tests come from
# slicerMacroBuildLoadableModule(... WITH_GENERIC_TESTS).
set(KIT qSlicer${MODULE_NAME}Module)
set(KIT_TEST_SRCS
  vtkMRMLFlowCenterlineParametersNodeTest1.cxx
  vtkSlicerFlowCenterlineLogicTest1.cxx
  qSlicerFlowCenterlineModuleWidgetTest1.cxx
  vtkMRMLMarkupsJsonReadTest1.cxx
  )
if(Slicer_BUILD_CLI_SUPPORT)
  list(APPEND KIT_TEST_SRCS qSlicerFlowCenterlineModuleCLITest1.cxx)
endif()
slicerMacroConfigureModuleCxxTestDriver(
  NAME ${KIT}
  SOURCES ${KIT_TEST_SRCS}
  TARGET_LIBRARIES FlowCenterlinePhantoms FlowCenterlineOutput vtkSlicerMarkupsModuleLogic vtkSlicerMarkupsModuleMRML ${FLOWCENTERLINE_QT_TEST_LIBRARY}
  WITH_VTK_DEBUG_LEAKS_CHECK
  WITH_VTK_ERROR_OUTPUT_CHECK
  )
simple_test(vtkMRMLFlowCenterlineParametersNodeTest1)
simple_test(vtkSlicerFlowCenterlineLogicTest1)
simple_test(qSlicerFlowCenterlineModuleWidgetTest1 $<TARGET_FILE:FlowCenterlineCLI>)
simple_test(vtkMRMLMarkupsJsonReadTest1 ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(vtkSlicerFlowCenterlineLogicTest1 qSlicerFlowCenterlineModuleWidgetTest1 PROPERTIES TIMEOUT 600)
if(Slicer_BUILD_CLI_SUPPORT)
  # Apply through Slicer's CLI logic: a run, an aborting CLI, Cancel.
  simple_test(qSlicerFlowCenterlineModuleCLITest1 $<TARGET_FILE:FlowCenterlineCLI>)
  set_tests_properties(qSlicerFlowCenterlineModuleCLITest1 PROPERTIES TIMEOUT 600)
endif()
