# Tetrahedral mesh of the lumen (TetGen 1.5), sized from the local vessel radius.
add_library(FlowCenterlineMesh STATIC
  LocalRadius.cxx
  LumenMesher.cxx
  MeshPieces.cxx
  SelfIntersections.cxx
  SizeField.cxx
  SurfaceCoarsening.cxx
  SurfaceRemeshing.cxx
  TetGenExchange.cxx
  TetGenExecutable.cxx
  TetGenRunner.cxx
)
target_include_directories(FlowCenterlineMesh PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/../Boundaries) # CappedSurface.h (header only)
target_link_libraries(FlowCenterlineMesh
  PUBLIC FlowCenterlineCore VTK::CommonCore VTK::CommonDataModel
  PRIVATE FlowCenterlineSurface VTK::FiltersCore VTK::FiltersGeneral VTK::vtksys TetGen::TetGen)
set_target_properties(FlowCenterlineMesh PROPERTIES POSITION_INDEPENDENT_CODE ON)

# flowcenterline-tetgen: TetGen in a process of its own, so that a TetGen
# crash fails the run instead of ending the program (TetGenRunner.h). It sits
# beside the flowcenterline tool, or beside the Slicer module's library, where
# they look for it; programs elsewhere in the build tree find it here.
# Only TetGen and the exchange format: it starts in a few milliseconds.
add_executable(flowcenterline-tetgen FlowCenterlineTetGen.cxx TetGenExchange.cxx)
target_include_directories(flowcenterline-tetgen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../Core)
target_link_libraries(flowcenterline-tetgen PRIVATE TetGen::TetGen)
if(Slicer_DIR)
  # In a folder of its own beside the module's library: Slicer takes every
  # executable in a module folder for a CLI module and reports one that is not
  # (qSlicerFlowCenterlineModule.cxx looks in this folder).
  set_target_properties(flowcenterline-tetgen PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${Slicer_QTLOADABLEMODULES_BIN_DIR}/FlowCenterlineTools)
  install(TARGETS flowcenterline-tetgen RUNTIME DESTINATION ${Slicer_INSTALL_QTLOADABLEMODULES_BIN_DIR}/FlowCenterlineTools
    COMPONENT RuntimeLibraries)
else()
  set_target_properties(flowcenterline-tetgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/CommandLine)
  install(TARGETS flowcenterline-tetgen RUNTIME DESTINATION bin)
endif()
target_compile_definitions(FlowCenterlineMesh PRIVATE
  FLOWCENTERLINE_TETGEN_BUILD_FOLDER="$<TARGET_FILE_DIR:flowcenterline-tetgen>")
# Whatever runs MeshLumen may start the helper: build it with them.
add_dependencies(FlowCenterlineMesh flowcenterline-tetgen)
