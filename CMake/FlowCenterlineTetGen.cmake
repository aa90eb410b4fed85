# TetGen::TetGen: the system's TetGen 1.5 (Debian's libtet1.5-dev) when it is
# found, else TetGen built here from its 1.5.0 source release. Slicer's
# extension factory has no TetGen, so the release is fetched at configure time
# (FetchContent, ExternalProject's configure-time form). Overrides, for a
# machine without network:
#   -DFLOWCENTERLINE_TETGEN_URL=file:///path/tetgen_1.5.0.orig.tar.gz
#   -DFETCHCONTENT_SOURCE_DIR_TETGEN=/path/tetgen1.5.0   (an unpacked release)
# -DFLOWCENTERLINE_BUILD_TETGEN=ON builds it even where a system TetGen exists.
option(FLOWCENTERLINE_BUILD_TETGEN "Build TetGen from its source release even if a system TetGen is found" OFF)
set(FLOWCENTERLINE_TETGEN_URL "https://wias-berlin.de/software/tetgen/1.5/src/tetgen1.5.0.tar.gz"
  CACHE STRING "TetGen 1.5.0 source release (URL or file:// path)")
# The release as TetGen publishes it and Debian carries it (tetgen_1.5.0.orig.tar.gz).
set(FLOWCENTERLINE_TETGEN_URL_HASH "SHA256=4d114861d5ef2063afd06ef38885ec46822e90e7b4ea38c864f76493451f9cf3"
  CACHE STRING "Hash of the TetGen release archive (empty: not checked)")

if(NOT FLOWCENTERLINE_BUILD_TETGEN)
  find_path(TETGEN_INCLUDE_DIR tetgen.h)
  find_library(TETGEN_LIBRARY NAMES tet)
endif()

if(TETGEN_INCLUDE_DIR AND TETGEN_LIBRARY AND NOT FLOWCENTERLINE_BUILD_TETGEN)
  add_library(TetGen::TetGen UNKNOWN IMPORTED)
  set_target_properties(TetGen::TetGen PROPERTIES
    IMPORTED_LOCATION "${TETGEN_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS TETLIBRARY)
  message(STATUS "TetGen: ${TETGEN_LIBRARY}")
else()
  include(FetchContent)
  set(_fc_tetgen_hash)
  if(FLOWCENTERLINE_TETGEN_URL_HASH)
    set(_fc_tetgen_hash URL_HASH ${FLOWCENTERLINE_TETGEN_URL_HASH})
  endif()
  if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.24)
    list(APPEND _fc_tetgen_hash DOWNLOAD_EXTRACT_TIMESTAMP TRUE)
  endif()
  FetchContent_Declare(tetgen URL ${FLOWCENTERLINE_TETGEN_URL} ${_fc_tetgen_hash})
  FetchContent_GetProperties(tetgen)
  if(NOT tetgen_POPULATED)
    FetchContent_Populate(tetgen) # the sources only: TetGen's own CMakeLists builds an executable too
  endif()
  if(NOT EXISTS ${tetgen_SOURCE_DIR}/tetgen.cxx)
    message(FATAL_ERROR "TetGen: no tetgen.cxx in ${tetgen_SOURCE_DIR} (FLOWCENTERLINE_TETGEN_URL=${FLOWCENTERLINE_TETGEN_URL})")
  endif()
  add_library(FlowCenterlineTetGen STATIC ${tetgen_SOURCE_DIR}/tetgen.cxx ${tetgen_SOURCE_DIR}/predicates.cxx)
  target_compile_definitions(FlowCenterlineTetGen PUBLIC TETLIBRARY)
  target_include_directories(FlowCenterlineTetGen SYSTEM PUBLIC ${tetgen_SOURCE_DIR})
  set_target_properties(FlowCenterlineTetGen PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # Shewchuk's exact predicates must not be optimised (TetGen's makefile: -O0).
  if(MSVC)
    set_source_files_properties(${tetgen_SOURCE_DIR}/predicates.cxx PROPERTIES COMPILE_OPTIONS "/Od")
  else()
    set_source_files_properties(${tetgen_SOURCE_DIR}/predicates.cxx PROPERTIES COMPILE_OPTIONS "-O0")
  endif()
  # Third-party code: its warnings are not ours.
  if(NOT MSVC)
    target_compile_options(FlowCenterlineTetGen PRIVATE -w)
  endif()
  add_library(TetGen::TetGen ALIAS FlowCenterlineTetGen)
  message(STATUS "TetGen: built from ${FLOWCENTERLINE_TETGEN_URL}")
endif()
