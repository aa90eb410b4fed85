# The flowcenterline command-line tool (batch use, no GUI).
add_executable(flowcenterline
  flowcenterline.cxx
  CommandLineOptions.cxx
  RunSupport.cxx
  FlowCommand.cxx
  ExtractCommand.cxx
  PhantomCommand.cxx
  PathCommand.cxx
  ReportCommand.cxx
  BatchCommand.cxx
)
target_link_libraries(flowcenterline PRIVATE FlowCenterlinePipeline)
install(TARGETS flowcenterline RUNTIME DESTINATION bin)
# `flowcenterline report` renders only where VTK has its rendering modules.
if(TARGET FlowCenterlineReport)
  target_link_libraries(flowcenterline PRIVATE FlowCenterlineReport)
  target_compile_definitions(flowcenterline PRIVATE FLOWCENTERLINE_HAVE_REPORT)
endif()
