# flowcenterline-benchmark: wall time and peak memory per stage (not a test;
# timings do not belong in CTest).
if(TARGET FlowCenterlinePipeline)
  add_executable(flowcenterline-benchmark FlowCenterlineBenchmark.cxx)
  target_link_libraries(flowcenterline-benchmark PRIVATE FlowCenterlinePipeline VTK::FiltersModeling)
endif()
