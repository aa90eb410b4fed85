# The subcommands, shared by the flowcenterline tool and the Slicer CLI module.
add_library(FlowCenterlineCommands STATIC
  CommandLineOptions.cxx
  RunSupport.cxx
  FlowCommand.cxx
  ExtractCommand.cxx
  PhantomCommand.cxx
  PathCommand.cxx
  ReportCommand.cxx
  BatchCommand.cxx
)
target_include_directories(FlowCenterlineCommands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(FlowCenterlineCommands PUBLIC FlowCenterlinePipeline PRIVATE VTK::vtksys)
# `flowcenterline report` renders only where VTK has its rendering modules.
if(TARGET FlowCenterlineReport)
  target_link_libraries(FlowCenterlineCommands PRIVATE FlowCenterlineReport)
  target_compile_definitions(FlowCenterlineCommands PRIVATE FLOWCENTERLINE_HAVE_REPORT)
endif()

# The flowcenterline command-line tool (batch use, no GUI).
add_executable(flowcenterline flowcenterline.cxx)
target_link_libraries(flowcenterline PRIVATE FlowCenterlineCommands)
install(TARGETS flowcenterline RUNTIME DESTINATION bin)

# FlowCenterlineCLI: the computation as a Slicer CLI module (--xml describes it).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/SlicerCLI/FlowCenterlineCLI.xml FLOWCENTERLINE_CLI_XML)
configure_file(SlicerCLI/FlowCenterlineCLIXml.h.in ${CMAKE_CURRENT_BINARY_DIR}/SlicerCLI/FlowCenterlineCLIXml.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS SlicerCLI/FlowCenterlineCLI.xml)
add_executable(FlowCenterlineCLI SlicerCLI/FlowCenterlineCLI.cxx)
target_include_directories(FlowCenterlineCLI PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/SlicerCLI)
target_link_libraries(FlowCenterlineCLI PRIVATE FlowCenterlineCommands)
if(Slicer_DIR)
  # Where Slicer looks for CLI modules, in the build tree and in the package.
  set_target_properties(FlowCenterlineCLI PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${Slicer_CLIMODULES_BIN_DIR})
  install(TARGETS FlowCenterlineCLI RUNTIME DESTINATION ${Slicer_INSTALL_CLIMODULES_BIN_DIR} COMPONENT RuntimeLibraries)
else()
  install(TARGETS FlowCenterlineCLI RUNTIME DESTINATION bin)
endif()
