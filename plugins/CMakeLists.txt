# One folder per plugin: plugins/<kind>/<name>/ with its own CMakeLists.txt calling rif_add_plugin.
# Plugins depend on framework/ only, never on one another.
foreach(kind IN LISTS RIF_PLUGIN_KINDS)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${kind})
    file(GLOB plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*)
    list(SORT plugin_dirs)
    foreach(dir IN LISTS plugin_dirs)
      if(EXISTS ${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
      endif()
    endforeach()
  endif()
endforeach()
rif_generate_plugin_registry()
