# The report renders through X (Debian's VTK has no EGL/OSMesa): the test runs
# under xvfb-run -a when it exists; without a display it skips (77).
if(TARGET FlowCenterlineReport AND TARGET FlowCenterlinePipeline)
  add_executable(TestReport TestReport.cxx)
  target_link_libraries(TestReport PRIVATE FlowCenterlineReport FlowCenterlinePipeline VTK::IOImage VTK::IOXML)
  target_include_directories(TestReport PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(TestReport PRIVATE
    FLOWCENTERLINE_SHARED_DATA_DIR="${FLOWCENTERLINE_SHARED_DATA_DIR}"
    FLOWCENTERLINE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/Output")
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/Output)
  find_program(XVFB_RUN_EXECUTABLE xvfb-run)
  if(XVFB_RUN_EXECUTABLE)
    add_test(NAME TestReport COMMAND ${XVFB_RUN_EXECUTABLE} -a $<TARGET_FILE:TestReport>)
    # xvfb-run -a picks a free display number with no lock: two started at
    # once can take the same one, and one of them fails to start.
    set_tests_properties(TestReport PROPERTIES RESOURCE_LOCK XvfbDisplay)
  else()
    add_test(NAME TestReport COMMAND TestReport)
  endif()
  set_tests_properties(TestReport PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

# Under the sanitizers: the X/OpenGL driver that VTK loads for rendering keeps
# a few small allocations past its unloading, which LeakSanitizer reports from
# an "<unknown module>" no suppression can name. Leak checking is off for this
# rendering test only; every other AddressSanitizer and UBSan check stays on.
if(TARGET FlowCenterlineReport AND FLOWCENTERLINE_ENABLE_SANITIZERS)
  set_tests_properties(TestReport PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:strict_string_checks=1")
endif()
