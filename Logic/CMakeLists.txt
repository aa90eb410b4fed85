# One static library per pipeline stage, in the order the data flows.
# Each stage's folder says what it computes; Pipeline/ joins them.
set(FLOWCENTERLINE_STAGES
  Core        # shared types: meshes, boundaries, errors, progress
  Segmentation # labelmaps and segmentations to a lumen surface (ITK)
  Surface     # read, clean, orient and check a vessel surface
  Boundaries  # cut and cap the inlet and outlets
  Mesh        # tetrahedral mesh of the lumen (TetGen)
  Flow        # steady incompressible flow (finite volume)
  Isobars     # isobaric surfaces by marching tetrahedra, split into pieces
  Tree        # directed centerline tree from the isobar centers
  Spline      # Catmull-Rom fit through each branch
  Measurements # radius, length, curvature, tortuosity, stenosis
  Output      # centerline.vtp, paths.vtp, Markups curves, tree.json
  Report      # pictures and the HTML report (only with VTK's OpenGL rendering)
  Phantoms    # tubes with analytic centerlines, for tests and samples
  Pipeline    # the whole job, with progress and cancellation
  Filters     # the method as VTK filters (vtkAlgorithm subclasses over the stages)
)
# Developers working on some stages may build only those:
# -DFLOWCENTERLINE_ONLY_STAGES="Core;Mesh;Flow".
set(FLOWCENTERLINE_ONLY_STAGES "" CACHE STRING "Build only these stages (empty: all)")
foreach(stage ${FLOWCENTERLINE_STAGES})
  if(FLOWCENTERLINE_ONLY_STAGES AND NOT stage IN_LIST FLOWCENTERLINE_ONLY_STAGES)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
  # In an extension, the module's libraries export their link dependencies.
  if(Slicer_DIR AND TARGET FlowCenterline${stage})
    set_property(GLOBAL APPEND PROPERTY Slicer_TARGETS FlowCenterline${stage})
  endif()
endforeach()

# The Slicer module logic (only with -DSlicer_DIR): MRML nodes in and out,
# over Pipeline/. It sits here, as in Slicer's module template, but computes
# nothing itself.
if(Slicer_DIR)
  project(vtkSlicer${MODULE_NAME}ModuleLogic)
  SlicerMacroBuildModuleLogic(
    NAME vtkSlicer${MODULE_NAME}ModuleLogic
    EXPORT_DIRECTIVE "VTK_SLICER_${MODULE_NAME_UPPER}_MODULE_LOGIC_EXPORT"
    INCLUDE_DIRECTORIES ${vtkSlicer${MODULE_NAME}ModuleMRML_INCLUDE_DIRS}
    SRCS
      vtkSlicerFlowCenterlineLogic.cxx
      vtkSlicerFlowCenterlineLogic.h
    TARGET_LIBRARIES
      vtkSlicer${MODULE_NAME}ModuleMRML
      vtkSlicerMarkupsModuleMRML
      FlowCenterlinePipeline
      FlowCenterlineOutput
      FlowCenterlineBoundaries
      FlowCenterlineSurface
    )
endif()
