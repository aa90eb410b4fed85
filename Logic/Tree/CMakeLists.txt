# Directed centerline tree from the isobar piece centers (paper 3.4-3.5).
add_library(FlowCenterlineTree STATIC
  ArcLengthLevels.cxx
  CenterlineTree.cxx
  TreeBuilding.cxx
)
target_include_directories(FlowCenterlineTree PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineTree PUBLIC FlowCenterlineCore FlowCenterlineIsobars)
set_target_properties(FlowCenterlineTree PROPERTIES POSITION_INDEPENDENT_CODE ON)
