file(GLOB rif_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rif ${rif_cli_sources})
target_link_libraries(rif PRIVATE rif_framework rif_plugins CLI11::CLI11 nlohmann_json::nlohmann_json)
