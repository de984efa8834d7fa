add_subdirectory(rif)
if(RIF_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/rif-bench/CMakeLists.txt)
  add_subdirectory(rif-bench)
endif()
