# One GoogleTest executable per folder: tests/<module>/*_test.cpp -> rif_<module>_tests.
# Shared fixtures (synthetic assemblies, puzzles) live in tests/support/ and tests/data/.
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(rif_test_support STATIC ${support_sources})
# Tests include support/... and, for plugin tests, plugins/<kind>/<name>/<name>.hpp.
target_include_directories(rif_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_compile_definitions(rif_test_support PRIVATE
  RIF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RIF_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(rif_test_support PUBLIC rif_framework rif_plugins GTest::gtest)

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT test_dirs)
foreach(dir IN LISTS test_dirs)
  get_filename_component(name ${dir} NAME)
  if(NOT IS_DIRECTORY ${dir} OR name STREQUAL "support" OR name STREQUAL "data")
    continue()
  endif()
  file(GLOB test_sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(NOT test_sources)
    continue()
  endif()
  add_executable(rif_${name}_tests ${test_sources})
  target_link_libraries(rif_${name}_tests PRIVATE rif_test_support GTest::gtest_main Boost::graph)
  # Test names are prefixed with their folder ("analysis.Interlocking.X") so that
  # `ctest -R analysis` selects a module.
  gtest_discover_tests(rif_${name}_tests
    TEST_PREFIX "${name}."
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES ENVIRONMENT "RIF_CLI=$<TARGET_FILE:rif>"
    DISCOVERY_TIMEOUT 60)
  add_dependencies(rif_${name}_tests rif)
endforeach()

# The exporter tests read the files back with the formats' own libraries (tinygltf, lib3mf).
if(TARGET rif_export_tests)
  find_package(TinyGLTF CONFIG REQUIRED)
  target_link_libraries(rif_export_tests PRIVATE TinyGLTF::TinyGLTF ${LIB3MF_LIBRARY})
  target_include_directories(rif_export_tests SYSTEM PRIVATE ${LIB3MF_INCLUDE_DIR})
endif()

add_subdirectory(browser)

# `rif view --serve` is checked with cpp-httplib's client.
if(TARGET rif_cli_tests)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TEST_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  target_link_libraries(rif_cli_tests PRIVATE PkgConfig::TEST_HTTPLIB)
endif()
