# Tests write their files into Output/ beside them (FLOWCENTERLINE_TEST_OUTPUT_DIR).
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/Output)
set(libraries FlowCenterlineBoundaries FlowCenterlineSurface VTK::FiltersCore VTK::FiltersGeneral VTK::IOXML)
flowcenterline_add_test(CapTriangulatorTest SOURCES CapTriangulatorTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(BoundaryCutterTubeTest SOURCES BoundaryCutterTubeTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(BoundaryCutterErrorsTest SOURCES BoundaryCutterErrorsTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(BoundaryCutterAortaTest SOURCES BoundaryCutterAortaTest.cxx LIBRARIES ${libraries})

# Inputs without clicked endpoints: open rims, ModelFaceID caps, vessel tips,
# labelmaps; end to end through the pipeline.
flowcenterline_add_test(VesselEndsTest SOURCES VesselEndsTest.cxx
  LIBRARIES ${libraries} FlowCenterlinePhantoms FlowCenterlineOutput VTK::FiltersSources)
flowcenterline_add_test(AortaInputsTest SOURCES AortaInputsTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(AortaSegmentationPipelineTest SOURCES AortaSegmentationPipelineTest.cxx
  LIBRARIES FlowCenterlinePipeline)
# Phantoms voxelized at 0.1, 0.2 and 0.3 R: centerline within 3, 5 and 8 % of R.
flowcenterline_add_test(VoxelizedPhantom01RTest SOURCES VoxelizedPhantomPipelineTest.cxx
  LIBRARIES FlowCenterlinePipeline ARGS y 0.1 0.03)
flowcenterline_add_test(VoxelizedPhantom02RTest SOURCES VoxelizedPhantomPipelineTest.cxx
  LIBRARIES FlowCenterlinePipeline ARGS y 0.2 0.05)
flowcenterline_add_test(VoxelizedPhantom03RTest SOURCES VoxelizedPhantomPipelineTest.cxx
  LIBRARIES FlowCenterlinePipeline ARGS y 0.3 0.08)
# Accuracy on the open-ended aorta: within 5 % of VMTK's mean radius.
flowcenterline_add_test(AortaOpenEndsAccuracyTest SOURCES AortaOpenEndsAccuracyTest.cxx
  LIBRARIES FlowCenterlinePipeline VTK::IOXML)

# Issue 13: flat marching-cubes ends used as caps, warped open rims trimmed.
# Endpoints inside the lumen a little before an end, or on the side wall there.
flowcenterline_add_test(EndpointsInsideLumenTest SOURCES EndpointsInsideLumenTest.cxx LIBRARIES ${libraries} FlowCenterlinePhantoms)
# Holes in the side of the wall are closed; vessel ends, however ragged, are not.
flowcenterline_add_test(WallHolesTest SOURCES WallHolesTest.cxx LIBRARIES ${libraries} FlowCenterlinePhantoms)
target_include_directories(WallHolesTest PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../Pipeline) # InputPhantoms.h
# Flaps and repeated facets, and a noisy marching-cubes vessel, through PrepareSurface.
flowcenterline_add_test(PreparedSurfaceTest SOURCES PreparedSurfaceTest.cxx
  LIBRARIES ${libraries} FlowCenterlinePhantoms FlowCenterlineMesh VTK::FiltersSources)
flowcenterline_add_test(FlatAndRaggedEndsTest SOURCES FlatAndRaggedEndsTest.cxx
  LIBRARIES ${libraries} FlowCenterlinePhantoms VTK::FiltersCore ARGS crossing)
target_include_directories(FlatAndRaggedEndsTest PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../Pipeline) # InputPhantoms.h
foreach(part flat ragged decimated)
  add_test(NAME FlatAndRaggedEndsTest_${part} COMMAND FlatAndRaggedEndsTest ${part})
  set_tests_properties(FlatAndRaggedEndsTest_${part} PROPERTIES TIMEOUT 300)
endforeach()
