# End-to-end accuracy: surface in, centerline out, through fc::FlowCenterlinePipeline.
# PipelineAccuracyReport is a command (no test): it prints the figures of each
# knob (aorta vs VMTK, the paper's Tables 1-2).
add_executable(PipelineAccuracyReport PipelineAccuracyReport.cxx)
target_link_libraries(PipelineAccuracyReport PRIVATE FlowCenterlinePipeline VTK::FiltersModeling)
target_include_directories(PipelineAccuracyReport PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(PipelineAccuracyReport PRIVATE
  FLOWCENTERLINE_SHARED_DATA_DIR="${FLOWCENTERLINE_SHARED_DATA_DIR}"
  FLOWCENTERLINE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/Output")

foreach(phantom helix stenosis bifurcation trifurcation noisy-helix noisy-bifurcation noisy-stenosis stenosis-on-caps)
  set(name PipelinePhantomsTest_${phantom})
  if(phantom STREQUAL helix)
    flowcenterline_add_test(${name} SOURCES PipelinePhantomsTest.cxx LIBRARIES FlowCenterlinePipeline ARGS ${phantom})
    set(phantomsTarget ${name})
  else()
    add_test(NAME ${name} COMMAND ${phantomsTarget} ${phantom})
    set_tests_properties(${name} PROPERTIES TIMEOUT 300)
  endif()
endforeach()

flowcenterline_add_test(PipelineAortaTest SOURCES PipelineAortaTest.cxx LIBRARIES FlowCenterlinePipeline)
flowcenterline_add_test(PipelineTablesTest SOURCES PipelineTablesTest.cxx LIBRARIES FlowCenterlinePipeline)

# Issue 13 (items 3, 4): ModelFaceID models with several wall faces, labelmaps
# surfaces that fall into pieces or have holes in the wall, and hard-decimated models, each with no extra flags.
foreach(input modelfaces-one-wall modelfaces-walls modelfaces-walls-given surface-strays wall-holes decimated
    labelmap-specks labelmap-diagonal labelmap-bridges threshold-noise)
  set(name PipelineInputsTest_${input})
  if(input STREQUAL modelfaces-one-wall)
    flowcenterline_add_test(${name} SOURCES PipelineInputsTest.cxx LIBRARIES FlowCenterlinePipeline VTK::FiltersSources VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling ARGS ${input})
    set(inputsTarget ${name})
  else()
    add_test(NAME ${name} COMMAND ${inputsTarget} ${input})
    set_tests_properties(${name} PROPERTIES TIMEOUT 300)
  endif()
endforeach()

# Issue 13, item 1: marching-cubes vessels with flat, grid-aligned ends
# (shape, grid spacing / R, angle of the grid to the vessel, noise / R, endpoints).
set(flatEndCases
  "straight 0.125 20 0 auto"
  "straight 0.08 45 0 given"
  "torus 0.125 20 0 given"
  "torus 0.125 45 0.05 auto"
  "y 0.125 0 0 given"
  "y 0.125 20 0.05 given"
  "y 0.125 45 0 auto"
  "trifurcation 0.1 20 0 given"
  "stenosis 0.05 0 0 given"
  "stenosis 0.05 45 0.05 auto"
  "y 0.125 0 0.06 given"
  "y 0.125 45 0.06 auto")
# Accuracy only, no code path the cases above miss: left out of the sanitizer
# build, where it alone takes about 100 s, to keep CI inside its time.
if(NOT FLOWCENTERLINE_ENABLE_SANITIZERS)
  list(APPEND flatEndCases "trifurcation 0.1 20 0.06 auto")
endif()
flowcenterline_add_test(PipelineFlatEndsTest SOURCES PipelineFlatEndsTest.cxx LIBRARIES FlowCenterlinePipeline
  ARGS straight 0.125 0 0 given)
foreach(case IN LISTS flatEndCases)
  string(REPLACE " " ";" arguments "${case}")
  string(REPLACE " " "_" suffix "${case}")
  add_test(NAME PipelineFlatEndsTest_${suffix} COMMAND PipelineFlatEndsTest ${arguments})
  set_tests_properties(PipelineFlatEndsTest_${suffix} PROPERTIES TIMEOUT 1500)
endforeach()

# Issue 13, item 2: open surfaces with tilted, warped and saw-tooth rims
# (shape, rim, angle of the grid to the vessel).
flowcenterline_add_test(PipelineOpenRimsTest SOURCES PipelineOpenRimsTest.cxx LIBRARIES FlowCenterlinePipeline
  ARGS straight tilted 0)
foreach(case "straight warped 20" "straight sawtooth 0" "torus warped 0" "torus sawtooth 45" "torus tilted 20"
    "y warped 20" "y sawtooth 0")
  string(REPLACE " " ";" arguments "${case}")
  string(REPLACE " " "_" suffix "${case}")
  add_test(NAME PipelineOpenRimsTest_${suffix} COMMAND PipelineOpenRimsTest ${arguments})
  set_tests_properties(PipelineOpenRimsTest_${suffix} PROPERTIES TIMEOUT 300)
endforeach()
