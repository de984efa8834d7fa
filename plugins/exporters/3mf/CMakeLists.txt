# exporters.3mf: every part laid flat on print plates, as 3MF (lib3mf, Debian's lib3mf-dev).
# lib3MF.pc also asks for -lzip -lz, which only a static lib3mf needs; the shared library
# brings its own, so the library and its headers are found directly.
find_path(LIB3MF_INCLUDE_DIR Model/COM/NMR_DLLInterfaces.h PATH_SUFFIXES lib3mf REQUIRED)
find_library(LIB3MF_LIBRARY NAMES 3MF lib3MF REQUIRED)
rif_add_plugin(KIND exporters NAME 3mf SOURCES 3mf.cpp plates.cpp)
target_include_directories(rif_plugin_exporters_3mf SYSTEM PRIVATE ${LIB3MF_INCLUDE_DIR})
target_link_libraries(rif_plugin_exporters_3mf PRIVATE ${LIB3MF_LIBRARY})
