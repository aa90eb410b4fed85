# Tests write their files into Output/ beside them (FLOWCENTERLINE_TEST_OUTPUT_DIR).
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/Output)
set(libraries FlowCenterlineSurface VTK::FiltersSources VTK::FiltersCore VTK::FiltersGeneral
  VTK::IOGeometry VTK::IOPLY VTK::IOXML)
flowcenterline_add_test(SurfaceReaderFormatsTest SOURCES SurfaceReaderFormatsTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(SurfaceReaderErrorsTest SOURCES SurfaceReaderErrorsTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(SurfaceCheckTest SOURCES SurfaceCheckTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(SurfaceReaderAortaTest SOURCES SurfaceReaderAortaTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(SurfaceComponentsTest SOURCES SurfaceComponentsTest.cxx LIBRARIES ${libraries})
