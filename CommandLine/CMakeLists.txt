# The flowcenterline command-line tool (batch use, no GUI).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/flowcenterline.cxx)
  add_executable(flowcenterline flowcenterline.cxx)
  target_link_libraries(flowcenterline PRIVATE FlowCenterlinePipeline)
  install(TARGETS flowcenterline RUNTIME DESTINATION bin)
endif()
