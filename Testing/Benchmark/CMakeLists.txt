# flowcenterline-benchmark: wall time and peak memory per stage, and the whole
# `extract` process against a peer program (not a test; timings do not belong
# in CTest).
if(TARGET FlowCenterlinePipeline)
  add_executable(flowcenterline-benchmark FlowCenterlineBenchmark.cxx BenchmarkShapes.cxx PeerComparison.cxx)
  target_link_libraries(flowcenterline-benchmark PRIVATE FlowCenterlinePipeline VTK::FiltersModeling VTK::CommonCore)
  if(TARGET flowcenterline)
    # The extract run the peer comparison times, unless --flowcenterline says otherwise.
    target_compile_definitions(flowcenterline-benchmark PRIVATE FLOWCENTERLINE_PROGRAM="$<TARGET_FILE:flowcenterline>")
    add_dependencies(flowcenterline-benchmark flowcenterline)
  endif()
endif()
