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
