# Tests write their files into Output/ beside them (FLOWCENTERLINE_TEST_OUTPUT_DIR).
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/Output)
set(libraries FlowCenterlineBoundaries FlowCenterlineSurface VTK::FiltersCore VTK::FiltersGeneral VTK::IOXML)
flowcenterline_add_test(CapTriangulatorTest SOURCES CapTriangulatorTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(BoundaryCutterTubeTest SOURCES BoundaryCutterTubeTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(BoundaryCutterErrorsTest SOURCES BoundaryCutterErrorsTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(BoundaryCutterAortaTest SOURCES BoundaryCutterAortaTest.cxx LIBRARIES ${libraries})
