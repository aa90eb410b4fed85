# Reliability: bad input fails cleanly, outputs are never half written, runs
# are deterministic, the batch command survives failing cases.
#
# These tests run the real flowcenterline binary. The corpus is partly
# committed (tiny hand-written files in Testing/BadInput/) and partly
# generated from one straight tube by GenerateBadInput (a test fixture).
if(NOT TARGET flowcenterline OR NOT TARGET FlowCenterlinePhantoms)
  return()
endif()

set(badInputSource ${CMAKE_CURRENT_SOURCE_DIR}/../../BadInput)
set(corpus ${CMAKE_CURRENT_BINARY_DIR}/BadInput)
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/Output)
set(runCase ${CMAKE_CURRENT_SOURCE_DIR}/RunBadInputCase.cmake)

add_executable(GenerateBadInput ${badInputSource}/GenerateBadInput.cxx)
target_link_libraries(GenerateBadInput PRIVATE FlowCenterlinePhantoms VTK::IOGeometry VTK::IOXML)
add_test(NAME BadInput.Generate COMMAND ${CMAKE_COMMAND} -E make_directory ${corpus})
add_test(NAME BadInput.GenerateCorpus COMMAND GenerateBadInput ${corpus})
set_tests_properties(BadInput.Generate PROPERTIES FIXTURES_SETUP BadInputFolder TIMEOUT 30)
set_tests_properties(BadInput.GenerateCorpus PROPERTIES FIXTURES_SETUP BadInputCorpus
  FIXTURES_REQUIRED BadInputFolder TIMEOUT 60)

# The generated tube: inlet cap centred at the origin, outlet at z = 20.
set(tubeEndpoints --inlet 0,0,0 --outlet 0,0,20)

# fc_bad_input_case(NAME INPUT FILE NAMES TEXT EXPECT REGEX [COMMAND extract|flow]
#                   [TIMEOUT s] [MISSING_FOLDER] [ARGS ...])
# MISSING_FOLDER: the output goes into a folder that does not exist.
# FILE relative to the corpus: "src:" prefix = committed file, else generated.
function(fc_bad_input_case name)
  cmake_parse_arguments(C "MISSING_FOLDER" "INPUT;NAMES;EXPECT;COMMAND;TIMEOUT" "ARGS" ${ARGN})
  if(NOT C_COMMAND)
    set(C_COMMAND extract)
  endif()
  if(NOT C_TIMEOUT)
    set(C_TIMEOUT 60)
  endif()
  set(fixture "")
  if(C_INPUT MATCHES "^src:(.*)$")
    set(input ${badInputSource}/${CMAKE_MATCH_1})
  else()
    set(input ${corpus}/${C_INPUT})
    set(fixture BadInputCorpus)
  endif()
  if(NOT DEFINED C_NAMES)
    get_filename_component(C_NAMES ${input} NAME)
  endif()
  set(folder ${scratch}/${name})
  set(createParent ON)
  if(C_MISSING_FOLDER)
    set(folder ${scratch}/${name}/missing)
    set(createParent OFF)
  endif()
  if(C_COMMAND STREQUAL "flow")
    set(output ${folder}/flow.vtu)
  else()
    set(output ${folder}/out)
  endif()
  set(arguments ${C_COMMAND} ${input} ${C_ARGS} -o ${output} --quiet)
  string(REPLACE ";" "|" arguments "${arguments}")
  add_test(NAME BadInput.${name}
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:flowcenterline> -DOUTPUT=${output} -DCREATE_PARENT=${createParent}
      -DNAMES=${C_NAMES} -DEXPECT=${C_EXPECT} -DARGS=${arguments} -P ${runCase})
  set_tests_properties(BadInput.${name} PROPERTIES TIMEOUT ${C_TIMEOUT} LABELS "BadInput")
  if(fixture)
    set_tests_properties(BadInput.${name} PROPERTIES FIXTURES_REQUIRED ${fixture})
  endif()
endfunction()

# Unreadable files.
fc_bad_input_case(EmptyStl INPUT src:empty.stl EXPECT "empty" ARGS ${tubeEndpoints})
fc_bad_input_case(EmptyVtp INPUT src:empty.vtp EXPECT "empty" ARGS ${tubeEndpoints})
fc_bad_input_case(NotASurfaceStl INPUT src:not-a-surface.stl EXPECT "truncated|could not be read" ARGS ${tubeEndpoints})
fc_bad_input_case(GarbageVtp INPUT src:garbage.vtp EXPECT "could not be read as VTP" ARGS ${tubeEndpoints})
fc_bad_input_case(TruncatedHeaderVtp INPUT src:truncated-header.vtp EXPECT "could not be read as VTP" ARGS ${tubeEndpoints})
fc_bad_input_case(TruncatedBinaryStl INPUT truncated-binary.stl EXPECT "truncated" ARGS ${tubeEndpoints})
fc_bad_input_case(TruncatedAsciiStl INPUT truncated-ascii.stl EXPECT "truncated" ARGS ${tubeEndpoints})
fc_bad_input_case(TruncatedAsciiVtp INPUT truncated-ascii.vtp EXPECT "could not be read as VTP" ARGS ${tubeEndpoints})
fc_bad_input_case(TruncatedAppendedVtp INPUT truncated-appended.vtp EXPECT "could not be read as VTP" ARGS ${tubeEndpoints})
fc_bad_input_case(MissingFile INPUT src:no-such-file.stl EXPECT "does not exist" ARGS ${tubeEndpoints})
fc_bad_input_case(UnknownExtension INPUT src:GenerateBadInput.cxx EXPECT "unknown extension" ARGS ${tubeEndpoints})

# Geometry without a lumen.
fc_bad_input_case(PointsOnly INPUT src:points-only.vtp EXPECT "no triangles" ARGS ${tubeEndpoints})
fc_bad_input_case(OneTriangle INPUT src:one-triangle.stl EXPECT "[a-z]" ARGS ${tubeEndpoints})
fc_bad_input_case(NanCoordinate INPUT nan-coordinate.vtp EXPECT "NaN or infinite" ARGS ${tubeEndpoints})
fc_bad_input_case(InfiniteCoordinate INPUT infinite-coordinate.stl EXPECT "NaN or infinite" ARGS ${tubeEndpoints})
fc_bad_input_case(ZeroAreaTriangles INPUT zero-area-triangles.stl EXPECT "no triangles" ARGS ${tubeEndpoints})
fc_bad_input_case(HugeVertex INPUT huge-vertex.vtp EXPECT "[a-z]" ARGS ${tubeEndpoints})
fc_bad_input_case(HugeCoordinates INPUT huge-coordinates.vtp EXPECT "[a-z]"
  ARGS --inlet 1e30,0,0 --outlet 1e30,0,20)
fc_bad_input_case(SelfIntersecting INPUT self-intersecting.stl EXPECT "intersect" ARGS ${tubeEndpoints})
# Without the check, TetGen meets the crossing itself (and may crash, in its
# own process): still an error naming the self-intersection.
fc_bad_input_case(SelfIntersectingUnchecked INPUT self-intersecting.stl EXPECT "intersect"
  ARGS ${tubeEndpoints} --no-intersection-check)
fc_bad_input_case(NonManifold INPUT non-manifold.stl EXPECT "manifold" ARGS ${tubeEndpoints})
fc_bad_input_case(TwoComponents INPUT two-components.stl EXPECT "component" ARGS ${tubeEndpoints})
fc_bad_input_case(HoleInWall INPUT hole-in-wall.stl EXPECT "open at a rim" ARGS ${tubeEndpoints})
# A few triangles missing from the wall are no bad input: closed, with a note.
add_test(NAME BadInput.SmallHoleInWallClosed COMMAND flowcenterline extract ${corpus}/small-hole-in-wall.stl
  ${tubeEndpoints} -o ${scratch}/SmallHoleInWallClosed/out)
set_tests_properties(BadInput.SmallHoleInWallClosed PROPERTIES FIXTURES_REQUIRED BadInputCorpus TIMEOUT 60
  PASS_REGULAR_EXPRESSION "note: closed 1 small hole in the vessel wall" FAIL_REGULAR_EXPRESSION "flowcenterline: ")

# Endpoints that do not fit the vessel.
fc_bad_input_case(InletOutside INPUT tube.stl NAMES "inlet" EXPECT "[a-z]" ARGS --inlet 500,500,500 --outlet 0,0,20)
fc_bad_input_case(OutletOutside INPUT tube.stl NAMES "outlet" EXPECT "[a-z]" ARGS --inlet 0,0,0 --outlet 0,0,900)
fc_bad_input_case(SameInletOutlet INPUT tube.stl NAMES "outlet" EXPECT "[a-z]" ARGS --inlet 0,0,0 --outlet 0,0,0)
fc_bad_input_case(NanEndpoint INPUT tube.stl NAMES "--inlet" EXPECT "not a number" ARGS --inlet nan,0,0 --outlet 0,0,20)
fc_bad_input_case(FlowInletOutside INPUT tube.stl COMMAND flow NAMES "inlet" EXPECT "[a-z]"
  ARGS --inlet 500,500,500 --outlet 0,0,20)
# A failed run makes no output folder (flow makes a missing one only to write its result).
fc_bad_input_case(FlowInletOutsideFolderMissing INPUT tube.stl COMMAND flow NAMES "inlet" EXPECT "[a-z]" MISSING_FOLDER
  ARGS --inlet 500,500,500 --outlet 0,0,20)
fc_bad_input_case(InletOutsideFolderMissing INPUT tube.stl NAMES "inlet" EXPECT "[a-z]" MISSING_FOLDER
  ARGS --inlet 500,500,500 --outlet 0,0,20)

flowcenterline_add_test(TestMemoryGuard SOURCES TestMemoryGuard.cxx LIBRARIES FlowCenterlinePipeline)

# Segmentation input (.seg.nrrd) cases, when the tool reads labelmaps (--segment).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/../../../CommandLine/CommandLineOptions.cxx commandLineSource)
if(commandLineSource MATCHES "\"segment\"")
  fc_bad_input_case(EmptySegmentation INPUT src:empty.seg.nrrd EXPECT "empty|could not be read|cannot be read" ARGS ${tubeEndpoints})
  fc_bad_input_case(TruncatedHeaderSegmentation INPUT src:truncated-header.seg.nrrd EXPECT "[a-z]" ARGS ${tubeEndpoints})
  fc_bad_input_case(TruncatedSegmentation INPUT truncated.seg.nrrd EXPECT "[a-z]"
    ARGS --inlet 2.75,2.75,0 --outlet 2.75,2.75,5.5)
  fc_bad_input_case(OneVoxelVessel INPUT one-voxel.seg.nrrd EXPECT "[a-z]"
    ARGS --inlet 3,3,2.5 --outlet 3,3,3.5)
  # With --auto-endpoints too, a failed run leaves nothing (the endpoints for
  # review are written only after a successful run).
  fc_bad_input_case(OneVoxelVesselAutoEnds INPUT one-voxel.seg.nrrd EXPECT "[a-z]" ARGS --auto-endpoints)
  # A segment name with quotes, a semicolon, a backslash and UTF-8: asked for
  # under a wrong name, the error must list the real one without mangling.
  fc_bad_input_case(OddSegmentName INPUT odd-name.seg.nrrd EXPECT "Vessel; \"left\""
    ARGS --segment "Vesse1 \"right\"" --inlet 2.75,2.75,0 --outlet 2.75,2.75,5.5)
endif()

# The memory guard through the tool, when --max-memory is wired.
if(commandLineSource MATCHES "max-memory")
  fc_bad_input_case(MemoryLimit INPUT tube.stl NAMES "--max-memory" EXPECT "--cells-across"
    ARGS ${tubeEndpoints} --cells-across 16 --straight-cells-across 16 --max-memory 80M)
endif()

# Whole-tool runs: determinism, no lost results, batch.
foreach(check determinism rerun interrupt tetgen-crash batch)
  add_test(NAME Reliability.${check}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ReliabilityRuns.sh ${check} $<TARGET_FILE:flowcenterline>
      ${corpus} ${scratch}/${check})
  set_tests_properties(Reliability.${check} PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED BadInputCorpus LABELS "Reliability")
endforeach()

# Bad batch lists: refused before anything is written.
fc_bad_input_case(BatchUnclosedQuote INPUT src:batch-unclosed-quote.csv COMMAND batch EXPECT "quote")
fc_bad_input_case(BatchUnquotedPoints INPUT src:batch-unquoted-points.csv COMMAND batch EXPECT "quote fields holding commas")
fc_bad_input_case(BatchNoCases INPUT src:batch-no-cases.csv COMMAND batch EXPECT "no cases")
