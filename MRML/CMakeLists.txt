# The module's MRML node (built only with -DSlicer_DIR): the parameters of a
# run and references to its input and output nodes, saved with the scene.
project(vtkSlicer${MODULE_NAME}ModuleMRML)
set(KIT ${PROJECT_NAME})

SlicerMacroBuildModuleMRML(
  NAME ${KIT}
  EXPORT_DIRECTIVE "VTK_SLICER_${MODULE_NAME_UPPER}_MODULE_MRML_EXPORT"
  SRCS
    vtkMRMLFlowCenterlineParametersNode.cxx
    vtkMRMLFlowCenterlineParametersNode.h
  TARGET_LIBRARIES
    ${MRML_LIBRARIES}
    vtkSlicerMarkupsModuleMRML
    # Only for the defaults of fc::PipelineParameters (header-only use).
    FlowCenterlinePipeline
  )
