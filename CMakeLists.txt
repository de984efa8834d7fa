cmake_minimum_required(VERSION 3.22)
project(rif VERSION 0.1.0 LANGUAGES CXX)

# rif: reconfigurable interlocking furniture. See README.md and ../shared/DESIGN.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RIF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RIF_BUILD_BENCH "Build tools/rif-bench (Google Benchmark)" ON)
option(RIF_WERROR "Treat warnings as errors" OFF)

find_program(RIF_CCACHE ccache)
if(RIF_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${RIF_CCACHE})
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports -Wrestrict false positives inside libstdc++'s std::string concatenation
  # (GCC bug 105329); they drown real warnings.
  add_compile_options(-Wno-restrict)
endif()
if(RIF_WERROR)
  add_compile_options(-Werror)
endif()

# Dependencies: all from Debian 12 packages (see tools/setup.sh).
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
# CGAL ships a FindOpenMesh.cmake that would shadow OpenMesh's own config: ask for CONFIG mode.
find_package(OpenMesh CONFIG REQUIRED)
find_package(CGAL REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)

include(cmake/RifPlugins.cmake)

add_subdirectory(framework)
add_subdirectory(plugins)
add_subdirectory(tools)

if(RIF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
endif()
