file(GLOB rif_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rif ${rif_cli_sources})
# `rif view --serve` (view_command.cpp): Debian's cpp-httplib.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(rif PRIVATE rif_framework rif_plugins CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::HTTPLIB)
