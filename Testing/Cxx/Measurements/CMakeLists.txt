flowcenterline_add_test(TestCurveGeometry SOURCES TestCurveGeometry.cxx LIBRARIES FlowCenterlineMeasurements)
flowcenterline_add_test(TestBranchMeasurements SOURCES TestBranchMeasurements.cxx LIBRARIES FlowCenterlineMeasurements)
flowcenterline_add_test(TestInscribedRadius SOURCES TestInscribedRadius.cxx
  LIBRARIES FlowCenterlineMeasurements VTK::FiltersSources VTK::FiltersCore)
flowcenterline_add_test(TestStenosis SOURCES TestStenosis.cxx LIBRARIES FlowCenterlineMeasurements)
flowcenterline_add_test(TestPathResampling SOURCES TestPathResampling.cxx LIBRARIES FlowCenterlineMeasurements)
# End to end, on a coarse mesh: one test per phantom, one executable.
if(TARGET FlowCenterlinePipeline)
  flowcenterline_add_test(TestMeasurementsPipeline SOURCES TestMeasurementsPipeline.cxx
    LIBRARIES FlowCenterlinePipeline ARGS stenosis TIMEOUT 600)
  foreach(phantom y helix torus)
    add_test(NAME TestMeasurementsPipeline_${phantom} COMMAND TestMeasurementsPipeline ${phantom})
    set_tests_properties(TestMeasurementsPipeline_${phantom} PROPERTIES TIMEOUT 600)
  endforeach()
endif()
