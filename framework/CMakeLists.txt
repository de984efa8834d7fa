# The core library. Each module lives in include/rif/<module>/ and src/<module>/.
# Sources are globbed per module (CONFIGURE_DEPENDS re-checks the glob at build time) so that a new
# file in a module needs no CMake edit; the module list itself is explicit.
set(RIF_MODULES geometry model graph analysis config plugin pipeline io render)
set(sources "")
foreach(module IN LISTS RIF_MODULES)
  file(GLOB module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/*.cpp)
  list(APPEND sources ${module_sources})
endforeach()

add_library(rif_framework STATIC ${sources})
target_include_directories(rif_framework PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rif_framework
  PUBLIC yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE Boost::graph TBB::tbb spdlog::spdlog
    # Mesh input (src/io/mesh.cpp) and mesh queries (src/geometry/mesh_query_cgal.cpp), the only
    # users; neither shows in a public header.
    OpenMeshCore CGAL::CGAL
    # PNG pictures (src/io/png.cpp).
    PNG::PNG)
