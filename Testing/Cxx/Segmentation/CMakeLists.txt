# Tests write their files into Output/ beside them (FLOWCENTERLINE_TEST_OUTPUT_DIR).
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/Output)
set(libraries FlowCenterlineSegmentation VTK::CommonDataModel)
flowcenterline_add_test(SegmentationHeaderTest SOURCES SegmentationHeaderTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(LabelmapReaderTest SOURCES LabelmapReaderTest.cxx TestImages.cxx LIBRARIES ${libraries} ${ITK_LIBRARIES})
flowcenterline_add_test(LabelmapSurfaceTest SOURCES LabelmapSurfaceTest.cxx
  LIBRARIES ${libraries} FlowCenterlinePhantoms FlowCenterlineSurface VTK::FiltersCore VTK::FiltersExtraction VTK::FiltersModeling
  VTK::FiltersSources)
flowcenterline_add_test(AortaLabelmapTest SOURCES AortaLabelmapTest.cxx LIBRARIES ${libraries} VTK::IOXML)
