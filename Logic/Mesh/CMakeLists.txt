# Tetrahedral mesh of the lumen (TetGen 1.5), sized from the local vessel radius.
add_library(FlowCenterlineMesh STATIC
  LocalRadius.cxx
  LumenMesher.cxx
  SelfIntersections.cxx
  SizeField.cxx
  SurfaceCoarsening.cxx
)
target_include_directories(FlowCenterlineMesh PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/../Boundaries) # CappedSurface.h (header only)
target_link_libraries(FlowCenterlineMesh
  PUBLIC FlowCenterlineCore VTK::CommonCore VTK::CommonDataModel
  PRIVATE FlowCenterlineSurface VTK::FiltersCore VTK::FiltersGeneral TetGen::TetGen)
set_target_properties(FlowCenterlineMesh PROPERTIES POSITION_INDEPENDENT_CODE ON)
