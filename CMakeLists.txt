cmake_minimum_required(VERSION 3.16)

# Debian's VTK 9.1 config needs C enabled and MPI found before VTK (VTK::mpi).
project(SlicerFlowCenterline VERSION 0.1.0 LANGUAGES C CXX)

# Inside 3D Slicer (-DSlicer_DIR=<Slicer build tree>) the same tree is an
# extension with one loadable module, "Flow Centerline"; without it, the
# standalone library, tool, viewer and tests build on Debian's packages alone.
if(Slicer_DIR)
  set(EXTENSION_NAME SlicerFlowCenterline)
  set(EXTENSION_HOMEPAGE "https://github.com/SlicerFlowCenterline/SlicerFlowCenterline")
  set(EXTENSION_CATEGORY "Vascular Modeling")
  set(EXTENSION_CONTRIBUTORS "SlicerFlowCenterline developers (SlicerFlowCenterline project)")
  # No ";" in the description: it would cut the generated .s4ext description short.
  set(EXTENSION_DESCRIPTION "Vessel centerlines from the isobaric surfaces of a steady flow simulation \
(tetrahedral lumen mesh, finite-volume Stokes or Navier-Stokes flow, marching tetrahedra, branch tree, \
Catmull-Rom splines), with Markups curves, measurements and a path export for catheter planning.")
  set(EXTENSION_ICONURL "https://raw.githubusercontent.com/SlicerFlowCenterline/SlicerFlowCenterline/main/Resources/Icons/FlowCenterline.png")
  set(EXTENSION_SCREENSHOTURLS "https://raw.githubusercontent.com/SlicerFlowCenterline/SlicerFlowCenterline/main/Resources/Screenshots/FlowCenterline-viewer.png")
  set(EXTENSION_DEPENDS "NA")
  find_package(MPI COMPONENTS C) # before Slicer finds Debian's VTK (VTK::mpi)
  find_package(Slicer REQUIRED)
  include(${Slicer_USE_FILE})
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLOWCENTERLINE_ENABLE_SANITIZERS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(FLOWCENTERLINE_ENABLE_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(MPI COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonTransforms
  FiltersCore FiltersGeneral FiltersGeometry FiltersModeling FiltersSources FiltersExtraction
  IOGeometry IOLegacy IOPLY IOXML ImagingCore
  OPTIONAL_COMPONENTS
  # Pictures (report) and the viewer; the library itself needs none of these.
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle IOImage
  RenderingContext2D RenderingContextOpenGL2 ChartsCore ViewsContext2D GUISupportQt)
if(Slicer_DIR AND NOT Slicer_USE_PYTHONQT)
  # Finding VTK again restores Debian's VTK_WRAP_PYTHON; Slicer without Python turned it off.
  set(VTK_WRAP_PYTHON OFF)
endif()
find_package(ITK REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIONRRD ITKIONIFTI ITKIOMeta)
include(${ITK_USE_FILE})
include(${CMAKE_CURRENT_SOURCE_DIR}/CMake/FlowCenterlineEigen.cmake)

include(${CMAKE_CURRENT_SOURCE_DIR}/CMake/FlowCenterlineTetGen.cmake)

# Real vessel data lives beside the repository, never in it.
set(FLOWCENTERLINE_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
  CACHE PATH "Folder holding vmtk/aorta-surface.vtp and the other real test data")

# Qt for the Widgets/ panel and the standalone viewer (optional): the major
# version Slicer was built with (5.15, or 6 from Slicer 5.10), else Qt 5.
if(Slicer_DIR AND DEFINED Slicer_REQUIRED_QT_VERSION)
  string(REGEX MATCH "^[0-9]+" _fc_qt_major "${Slicer_REQUIRED_QT_VERSION}")
  set(FLOWCENTERLINE_QT_VERSION_MAJOR ${_fc_qt_major})
else()
  set(FLOWCENTERLINE_QT_VERSION_MAJOR 5 CACHE STRING "Qt major version of the standalone build (5 or 6)")
endif()
set(_fc_qt Qt${FLOWCENTERLINE_QT_VERSION_MAJOR})
find_package(${_fc_qt} COMPONENTS Widgets Test QUIET)
set(FLOWCENTERLINE_QT_FOUND ${${_fc_qt}_FOUND})
set(FLOWCENTERLINE_QT_WIDGETS_LIBRARY ${_fc_qt}::Widgets)
set(FLOWCENTERLINE_QT_TEST_LIBRARY ${_fc_qt}::Test)

enable_testing()
if(Slicer_DIR)
  set(MODULE_NAME FlowCenterline)
  string(TOUPPER ${MODULE_NAME} MODULE_NAME_UPPER)
  add_subdirectory(MRML) # before Logic/, whose module logic includes it
endif()
add_subdirectory(Logic)
if(Slicer_DIR)
  set(FLOWCENTERLINE_WIDGETS_LIBRARY qSlicer${MODULE_NAME}ModuleWidgets)
else()
  set(FLOWCENTERLINE_WIDGETS_LIBRARY FlowCenterlineWidgets)
endif()
if(FLOWCENTERLINE_QT_FOUND AND TARGET VTK::GUISupportQt AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/Widgets/CMakeLists.txt)
  add_subdirectory(Widgets)
endif()

# The Slicer module: MRML node, module logic (in Logic/), module and widget.
if(Slicer_DIR)
  if(NOT TARGET ${FLOWCENTERLINE_WIDGETS_LIBRARY})
    message(FATAL_ERROR "The Slicer module needs the Widgets/ panel: ${_fc_qt} and VTK::GUISupportQt were not found")
  endif()
  # With Slicer's CLI support, Apply runs FlowCenterlineCLI through Slicer's
  # CLI logic; without it the panel computes in Slicer's process.
  set(_fc_module_cli_srcs "")
  set(_fc_module_cli_moc_srcs "")
  set(_fc_module_cli_libraries "")
  if(Slicer_BUILD_CLI_SUPPORT)
    set(_fc_module_cli_srcs qSlicerFlowCenterlineCLIRunner.cxx qSlicerFlowCenterlineCLIRunner.h)
    set(_fc_module_cli_moc_srcs qSlicerFlowCenterlineCLIRunner.h)
    set(_fc_module_cli_libraries qSlicerBaseQTCLI)
  endif()
  slicerMacroBuildLoadableModule(
    NAME ${MODULE_NAME}
    TITLE "Flow Centerline"
    EXPORT_DIRECTIVE "Q_SLICER_QTMODULES_${MODULE_NAME_UPPER}_EXPORT"
    INCLUDE_DIRECTORIES ${CMAKE_CURRENT_SOURCE_DIR}/Logic ${CMAKE_CURRENT_BINARY_DIR}/Logic
      ${CMAKE_CURRENT_SOURCE_DIR}/MRML ${CMAKE_CURRENT_BINARY_DIR}/MRML
      ${qSlicerMarkupsModuleWidgets_INCLUDE_DIRS}
    SRCS
      qSlicerFlowCenterlineModule.cxx qSlicerFlowCenterlineModule.h
      qSlicerFlowCenterlineModuleWidget.cxx qSlicerFlowCenterlineModuleWidget.h
      ${_fc_module_cli_srcs}
    MOC_SRCS qSlicerFlowCenterlineModule.h qSlicerFlowCenterlineModuleWidget.h
      ${_fc_module_cli_moc_srcs}
    TARGET_LIBRARIES vtkSlicer${MODULE_NAME}ModuleLogic ${FLOWCENTERLINE_WIDGETS_LIBRARY} qSlicerMarkupsModuleWidgets
      ${_fc_module_cli_libraries}
    RESOURCES Resources/qSlicerFlowCenterlineModule.qrc
    WITH_GENERIC_TESTS
    )
endif()

add_subdirectory(CommandLine)
add_subdirectory(Testing)

if(Slicer_DIR)
  include(${Slicer_EXTENSION_GENERATE_CONFIG})
  include(${Slicer_EXTENSION_CPACK})
endif()
