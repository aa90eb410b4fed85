# Tests are grouped by the stage they check; each group's CMakeLists.txt
# uses flowcenterline_add_test().
#
# A test that needs ../shared/data and cannot find it prints why and returns 77,
# which CTest reports as skipped.
function(flowcenterline_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBRARIES;ARGS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBRARIES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_compile_definitions(${name} PRIVATE
    FLOWCENTERLINE_SHARED_DATA_DIR="${FLOWCENTERLINE_SHARED_DATA_DIR}"
    FLOWCENTERLINE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/Output")
  add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${T_TIMEOUT})
endfunction()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/Output)

foreach(group Core Segmentation Surface Boundaries Mesh Flow Isobars Tree Spline Measurements Output Report Phantoms Pipeline Filters CommandLine Reliability)
  if(FLOWCENTERLINE_ONLY_STAGES AND NOT group IN_LIST FLOWCENTERLINE_ONLY_STAGES)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${group}/CMakeLists.txt)
    add_subdirectory(${group})
  endif()
endforeach()

# The Slicer module (built only with -DSlicer_DIR).
if(Slicer_DIR)
  add_subdirectory(SlicerModule)
endif()
