add_subdirectory(Cxx)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/Benchmark/CMakeLists.txt)
  add_subdirectory(Benchmark)
endif()
