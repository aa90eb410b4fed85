# Catmull-Rom splines through the centerline tree, and the extraction entry
# point joining isobars, tree and splines.
add_library(FlowCenterlineSpline STATIC
  CatmullRomSpline.cxx
  CenterlineExtraction.cxx
  LumenCheck.cxx
)
target_include_directories(FlowCenterlineSpline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineSpline PUBLIC FlowCenterlineCore FlowCenterlineIsobars FlowCenterlineTree)
set_target_properties(FlowCenterlineSpline PROPERTIES POSITION_INDEPENDENT_CODE ON)
