# Isobaric surfaces by marching tetrahedra, split into connected pieces.
add_library(FlowCenterlineIsobars STATIC
  IsobarLevels.cxx
  IsobarPolyData.cxx
  IsobarTopology.cxx
  MarchingTetrahedra.cxx
  PressureSampleTetrahedralization.cxx
  TetMeshLocator.cxx
  TetrahedronQuality.cxx
)
target_include_directories(FlowCenterlineIsobars PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineIsobars PUBLIC FlowCenterlineCore VTK::CommonCore VTK::CommonDataModel)
set_target_properties(FlowCenterlineIsobars PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The paper's Delaunay re-tetrahedralization of the pressure samples needs the
# Mesh stage; without it the function reports that it is unavailable.
if(TARGET FlowCenterlineMesh AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../Mesh/LumenMesher.h)
  target_link_libraries(FlowCenterlineIsobars PRIVATE FlowCenterlineMesh)
  target_compile_definitions(FlowCenterlineIsobars PRIVATE FLOWCENTERLINE_HAVE_DELAUNAY)
endif()
