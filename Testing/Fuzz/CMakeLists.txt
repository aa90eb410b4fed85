# libFuzzer targets for the parsers the project writes itself: JSON, Slicer
# point lists (.mrk.json), comma-separated text (case lists, .fcsv) and the
# .seg.nrrd header.
#
# With clang each target links libFuzzer (plus ASan/UBSan) and CTest fuzzes it
# for FLOWCENTERLINE_FUZZ_SECONDS, starting from the committed corpus in
# corpus/<target>/ (new inputs go to the build folder, never the source tree).
# With another compiler each target is a plain program that replays the
# committed corpus once, so every build checks it.
set(FLOWCENTERLINE_FUZZ_SECONDS 20 CACHE STRING "Seconds each libFuzzer target runs under CTest (clang only)")

set(fuzzWithLibFuzzer OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(fuzzWithLibFuzzer ON)
endif()

function(fc_add_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBRARIES" ${ARGN})
  foreach(library ${F_LIBRARIES})
    if(NOT TARGET ${library})
      return()
    endif()
  endforeach()
  set(corpusDir ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(fuzzWithLibFuzzer)
    add_executable(${name} ${name}.cxx ${F_SOURCES})
    set(sanitizers fuzzer)
    if(NOT FLOWCENTERLINE_ENABLE_SANITIZERS)
      set(sanitizers fuzzer,address,undefined)
    endif()
    target_compile_options(${name} PRIVATE -fsanitize=${sanitizers})
    target_link_options(${name} PRIVATE -fsanitize=${sanitizers})
    target_link_libraries(${name} PRIVATE ${F_LIBRARIES})
    set(work ${CMAKE_CURRENT_BINARY_DIR}/${name}-work)
    file(MAKE_DIRECTORY ${work}/new)
    add_test(NAME Fuzz.${name}
      COMMAND ${name} -max_total_time=${FLOWCENTERLINE_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
        -max_len=4096 -print_final_stats=1 -artifact_prefix=${work}/ ${work}/new ${corpusDir}
      WORKING_DIRECTORY ${work})
    math(EXPR timeout "${FLOWCENTERLINE_FUZZ_SECONDS} * 3 + 60")
    set_tests_properties(Fuzz.${name} PROPERTIES TIMEOUT ${timeout} LABELS "Fuzz")
  else()
    add_executable(${name} ${name}.cxx ${F_SOURCES} FuzzReplay.cxx)
    target_link_libraries(${name} PRIVATE ${F_LIBRARIES})
    add_test(NAME Fuzz.${name}.Corpus COMMAND ${name} ${corpusDir})
    set_tests_properties(Fuzz.${name}.Corpus PROPERTIES TIMEOUT 120 LABELS "Fuzz")
  endif()
endfunction()

fc_add_fuzz_target(FuzzJson LIBRARIES FlowCenterlineOutput)
fc_add_fuzz_target(FuzzPointList LIBRARIES FlowCenterlineOutput)
fc_add_fuzz_target(FuzzCsv LIBRARIES FlowCenterlineOutput)
# The header parser alone: the rest of FlowCenterlineSegmentation needs ITK,
# whose 5.2 headers refuse clang 14 ("Unsupported compiler").
set(segmentationDir ${CMAKE_CURRENT_SOURCE_DIR}/../../Logic/Segmentation)
if(EXISTS ${segmentationDir}/SegmentationHeader.cxx)
  fc_add_fuzz_target(FuzzSegmentationHeader SOURCES ${segmentationDir}/SegmentationHeader.cxx LIBRARIES FlowCenterlineCore)
  if(TARGET FuzzSegmentationHeader)
    target_include_directories(FuzzSegmentationHeader PRIVATE ${segmentationDir})
  endif()
endif()
