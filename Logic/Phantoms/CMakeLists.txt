# Tubes with analytic centerlines, for tests, benchmarks and the README sample.
add_library(FlowCenterlinePhantoms STATIC
  Phantom.cxx
  SweptTube.cxx
  TubePhantoms.cxx
  BranchingPhantoms.cxx
  PhantomModifiers.cxx
  NamedPhantoms.cxx
  LabelmapPhantoms.cxx
  MarchingCubesPhantoms.cxx
  OpenEndPhantoms.cxx
)
target_include_directories(FlowCenterlinePhantoms PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/../Boundaries) # CappedSurface.h (header only)
target_link_libraries(FlowCenterlinePhantoms PUBLIC
  FlowCenterlineCore
  VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::FiltersCore VTK::FiltersGeneral VTK::ImagingCore)
set_target_properties(FlowCenterlinePhantoms PROPERTIES POSITION_INDEPENDENT_CODE ON)
