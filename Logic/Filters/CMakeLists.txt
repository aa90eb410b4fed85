# The method as VTK filters: vtkAlgorithm subclasses over the fc:: stages, for
# VTK pipelines (reader -> vtkFlowLumenMesher -> vtkSteadyFlowSolver ->
# vtkIsobarCenterlineFilter -> writer) and the composite vtkFlowCenterlineFilter.
add_library(FlowCenterlineFilters STATIC
  FilterExecution.cxx
  vtkFlowLumenMesher.cxx
  vtkSteadyFlowSolver.cxx
  vtkIsobarCenterlineFilter.cxx
  vtkFlowCenterlineFilter.cxx
)
target_include_directories(FlowCenterlineFilters PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineFilters
  PUBLIC FlowCenterlineCore FlowCenterlineBoundaries FlowCenterlineMesh FlowCenterlineFlow FlowCenterlineSpline
    FlowCenterlineMeasurements FlowCenterlineOutput
    FlowCenterlinePipeline # MemoryGuard: the mesher refuses a mesh that would not fit, as the pipeline does
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
set_target_properties(FlowCenterlineFilters PROPERTIES POSITION_INDEPENDENT_CODE ON)
