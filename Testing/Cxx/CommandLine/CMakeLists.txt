# flowcenterline path and report as a user runs them: the Y phantom is
# extracted once (a fixture), then each command and its bad input.
if(NOT TARGET flowcenterline OR NOT TARGET FlowCenterlineOutput)
  return()
endif()

add_executable(CheckCommandLineOutput CheckCommandLineOutput.cxx)
target_link_libraries(CheckCommandLineOutput PRIVATE FlowCenterlineOutput VTK::IOXML VTK::IOImage)
target_include_directories(CheckCommandLineOutput PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(CheckCommandLineOutput PRIVATE
  FLOWCENTERLINE_SHARED_DATA_DIR="${FLOWCENTERLINE_SHARED_DATA_DIR}"
  FLOWCENTERLINE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/Output")

set(scratch ${CMAKE_CURRENT_BINARY_DIR}/Output)
set(script ${CMAKE_CURRENT_SOURCE_DIR}/CommandLineRuns.sh)
set(schema ${PROJECT_SOURCE_DIR}/Resources/Schema/path-v1.json)
find_program(XVFB_RUN_EXECUTABLE xvfb-run)
set(xvfbRun "")
if(XVFB_RUN_EXECUTABLE)
  set(xvfbRun ${XVFB_RUN_EXECUTABLE})
endif()

set(checks extract path path-errors)
# The report needs the rendering modules (see CommandLine/ReportCommand.cxx).
if(TARGET FlowCenterlineReport)
  list(APPEND checks report)
endif()
foreach(check ${checks})
  add_test(NAME CommandLine.${check}
    COMMAND bash ${script} ${check} $<TARGET_FILE:flowcenterline> $<TARGET_FILE:CheckCommandLineOutput>
      ${schema} ${scratch}/${check} ${xvfbRun})
  set_tests_properties(CommandLine.${check} PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77 LABELS "CommandLine")
  if(check STREQUAL "extract")
    set_tests_properties(CommandLine.${check} PROPERTIES FIXTURES_SETUP CommandLineExtract)
  else()
    # One at a time: path and path-errors both list the extract folder.
    set(locks CommandLineExtractFolder)
    if(check STREQUAL "report" AND xvfbRun)
      list(APPEND locks XvfbDisplay) # one xvfb-run -a at a time (see Testing/Cxx/Report)
    endif()
    set_tests_properties(CommandLine.${check} PROPERTIES FIXTURES_REQUIRED CommandLineExtract
      RESOURCE_LOCK "${locks}")
  endif()
endforeach()

# Under the sanitizers the X/OpenGL driver that VTK loads for rendering keeps a
# few small allocations past its unloading (an "<unknown module>" no
# suppression can name; see Testing/Cxx/Report): no leak checking for this
# rendering run only, every other AddressSanitizer and UBSan check stays on.
if(FLOWCENTERLINE_ENABLE_SANITIZERS AND "report" IN_LIST checks)
  set_tests_properties(CommandLine.report PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:strict_string_checks=1")
endif()

# The Slicer CLI module, run as Slicer runs it from its --xml description.
# FLOWCENTERLINE_SEM_XSD: SlicerExecutionModel's ModuleDescription.xsd, to
# validate the description against (from a SlicerExecutionModel source tree).
find_package(Python3 COMPONENTS Interpreter)
set(FLOWCENTERLINE_SEM_XSD "" CACHE FILEPATH "SlicerExecutionModel's ModuleDescription.xsd (optional)")
if(TARGET FlowCenterlineCLI AND Python3_Interpreter_FOUND)
  add_test(NAME CommandLine.slicer-cli
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/SlicerCLIRun.py $<TARGET_FILE:FlowCenterlineCLI>
      $<TARGET_FILE:flowcenterline> ${scratch}/slicer-cli "${FLOWCENTERLINE_SEM_XSD}")
  set_tests_properties(CommandLine.slicer-cli PROPERTIES TIMEOUT 300 LABELS "CommandLine")
endif()

# The cohort workflow (Workflow/, Snakemake) on generated cases: locally with
# -j 2, killed and resumed; then the same case list through a single-node
# Slurm started by the test (skipped when snakemake or Slurm is missing). It
# is Python orchestration over the same binary, so the sanitizer build, which
# runs the whole suite again, leaves it out.
if(NOT FLOWCENTERLINE_ENABLE_SANITIZERS AND Python3_Interpreter_FOUND)
  set(workflowRun ${CMAKE_CURRENT_SOURCE_DIR}/WorkflowRun.py)
  set(workflowFlags "")
  if(NOT TARGET FlowCenterlineReport)
    set(workflowFlags --no-report)
  endif()
  add_test(NAME CommandLine.workflow
    COMMAND ${Python3_EXECUTABLE} ${workflowRun} local $<TARGET_FILE:flowcenterline> ${PROJECT_SOURCE_DIR}/Workflow
      ${scratch}/workflow ${workflowFlags})
  set_tests_properties(CommandLine.workflow PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS "CommandLine"
    FIXTURES_SETUP WorkflowLocalRun)
  add_test(NAME CommandLine.workflow-slurm
    COMMAND ${Python3_EXECUTABLE} ${workflowRun} slurm $<TARGET_FILE:flowcenterline> ${PROJECT_SOURCE_DIR}/Workflow
      ${scratch}/workflow-slurm ${scratch}/workflow ${workflowFlags})
  set_tests_properties(CommandLine.workflow-slurm PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS "CommandLine"
    FIXTURES_REQUIRED WorkflowLocalRun)
endif()
