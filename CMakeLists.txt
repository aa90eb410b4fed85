cmake_minimum_required(VERSION 3.16)

# Debian's VTK 9.1 config needs C enabled and MPI found before VTK (VTK::mpi).
project(SlicerFlowCenterline VERSION 0.1.0 LANGUAGES C CXX)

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
find_package(ITK REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIONRRD ITKIONIFTI ITKIOMeta)
include(${ITK_USE_FILE})
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)
add_library(TetGen::TetGen UNKNOWN IMPORTED)
set_target_properties(TetGen::TetGen PROPERTIES
  IMPORTED_LOCATION "${TETGEN_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}"
  INTERFACE_COMPILE_DEFINITIONS TETLIBRARY)

# Real vessel data lives beside the repository, never in it.
set(FLOWCENTERLINE_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
  CACHE PATH "Folder holding vmtk/aorta-surface.vtp and the other real test data")

# Qt5 for the Widgets/ panel and the standalone viewer (optional).
find_package(Qt5 COMPONENTS Widgets Test QUIET)

enable_testing()
add_subdirectory(Logic)
if(Qt5_FOUND AND TARGET VTK::GUISupportQt AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/Widgets/CMakeLists.txt)
  add_subdirectory(Widgets)
endif()
add_subdirectory(CommandLine)
add_subdirectory(Testing)

if(Slicer_DIR)
  add_subdirectory(MRML)
endif()
