# Eigen3::Eigen: the system's Eigen 3 (Debian's libeigen3-dev) when it is
# found, else the Eigen 3 that ITK bundles (ITKInternalEigen3, what a Slicer
# build tree and Slicer's extension factory have: ITK's headers under
# itkeigen/). -DFLOWCENTERLINE_USE_SYSTEM_EIGEN=OFF takes ITK's even where a
# system Eigen exists. Include after find_package(ITK).
option(FLOWCENTERLINE_USE_SYSTEM_EIGEN "Use the system's Eigen 3 when it is found (else the Eigen 3 bundled with ITK)" ON)

if(FLOWCENTERLINE_USE_SYSTEM_EIGEN)
  find_package(Eigen3 3.3 QUIET NO_MODULE)
endif()
if(FLOWCENTERLINE_USE_SYSTEM_EIGEN AND TARGET Eigen3::Eigen)
  message(STATUS "Eigen: ${EIGEN3_INCLUDE_DIR}")
else()
  # ITK's Eigen is included as <itkeigen/Eigen/...>; the project's sources say
  # <Eigen/...>, so the folder itself goes on the include path.
  find_path(FLOWCENTERLINE_ITK_EIGEN_INCLUDE_DIR Eigen/Core
    PATHS ${ITK_INCLUDE_DIRS} PATH_SUFFIXES itkeigen NO_DEFAULT_PATH)
  if(NOT FLOWCENTERLINE_ITK_EIGEN_INCLUDE_DIR)
    message(FATAL_ERROR "Eigen 3: no system Eigen 3 found (Eigen3_DIR), and ITK (${ITK_DIR}) has no bundled "
      "Eigen (itkeigen/Eigen/Core in ${ITK_INCLUDE_DIRS}); install Eigen 3.3 or later or give -DEigen3_DIR=")
  endif()
  add_library(Eigen3::Eigen INTERFACE IMPORTED)
  set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${FLOWCENTERLINE_ITK_EIGEN_INCLUDE_DIR}")
  message(STATUS "Eigen: ITK's bundled Eigen 3, ${FLOWCENTERLINE_ITK_EIGEN_INCLUDE_DIR}")
endif()
