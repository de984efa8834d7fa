# exporters.viewer: OUT/viewer/index.html, a three.js page that works offline from its folder.
# The page's script is bundled from tools/viewer/src with three.js from npm (tools/setup.sh
# installs it) and compiled into the plugin, so that rif writes the viewer without looking for
# files at run time.
find_program(RIF_NODE node)
set(viewer_dir ${PROJECT_SOURCE_DIR}/tools/viewer)
if(NOT RIF_NODE OR NOT EXISTS ${viewer_dir}/node_modules/three/package.json OR
   NOT EXISTS ${viewer_dir}/node_modules/esbuild/package.json)
  message(FATAL_ERROR "exporters.viewer needs Node.js and tools/viewer/node_modules (three.js, esbuild): "
                      "run `bash tools/setup.sh`, or `npm ci --prefix tools/viewer`")
endif()
file(GLOB viewer_sources CONFIGURE_DEPENDS ${viewer_dir}/src/*)
set(viewer_assets ${CMAKE_BINARY_DIR}/generated/viewer_assets.cpp)
add_custom_command(
  OUTPUT ${viewer_assets}
  COMMAND ${RIF_NODE} ${viewer_dir}/build.mjs ${viewer_assets}
  DEPENDS ${viewer_sources} ${viewer_dir}/build.mjs ${viewer_dir}/package-lock.json
  WORKING_DIRECTORY ${viewer_dir}
  COMMENT "Bundling the viewer (tools/viewer/src with three.js)"
  VERBATIM)
rif_add_plugin(KIND exporters NAME viewer SOURCES viewer.cpp viewer_data.cpp ${viewer_assets})
target_include_directories(rif_plugin_exporters_viewer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
