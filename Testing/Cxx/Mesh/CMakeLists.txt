flowcenterline_add_test(TestMeshStraightTube SOURCES TestMeshStraightTube.cxx
  LIBRARIES FlowCenterlineMesh FlowCenterlinePhantoms VTK::FiltersCore VTK::FiltersGeneral)
target_include_directories(TestMeshStraightTube PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../Phantoms)
flowcenterline_add_test(TestDelaunayTetrahedralize SOURCES TestDelaunayTetrahedralize.cxx
  LIBRARIES FlowCenterlineMesh)
flowcenterline_add_test(TestSelfIntersections SOURCES TestSelfIntersections.cxx
  LIBRARIES FlowCenterlineMesh FlowCenterlinePhantoms)
if(TARGET FlowCenterlineBoundaries AND TARGET FlowCenterlineSurface)
  target_link_libraries(TestSelfIntersections PRIVATE FlowCenterlineBoundaries FlowCenterlineSurface)
  target_compile_definitions(TestSelfIntersections PRIVATE FC_TEST_AORTA)
endif()
if(TARGET FlowCenterlinePipeline)
  flowcenterline_add_test(TestSurfaceCoarsening SOURCES TestSurfaceCoarsening.cxx
    LIBRARIES FlowCenterlinePipeline FlowCenterlineMesh FlowCenterlinePhantoms FlowCenterlineSurface VTK::FiltersModeling)
endif()
# TetGen through the flowcenterline-tetgen helper: exchange files, same mesh,
# crashes and self-intersecting surfaces as errors.
flowcenterline_add_test(TestTetGenHelper SOURCES TestTetGenHelper.cxx
  LIBRARIES FlowCenterlineMesh FlowCenterlinePhantoms VTK::vtksys TetGen::TetGen
  ARGS $<TARGET_FILE:flowcenterline-tetgen>)
add_dependencies(TestTetGenHelper flowcenterline-tetgen)
flowcenterline_add_test(TestMeshPieces SOURCES TestMeshPieces.cxx
  LIBRARIES FlowCenterlineMesh FlowCenterlinePhantoms)
target_include_directories(TestMeshPieces PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../Phantoms)
flowcenterline_add_test(TestMeshCoarseWall SOURCES TestMeshCoarseWall.cxx
  LIBRARIES FlowCenterlineMesh)
flowcenterline_add_test(TestSurfaceRemeshing SOURCES TestSurfaceRemeshing.cxx
  LIBRARIES FlowCenterlineMesh)
