# exporters.gltf: a glTF 2.0 binary (.glb) per design, with the disassembly as an animation
# (tinygltf, Debian's libtinygltf-dev).
find_package(TinyGLTF CONFIG REQUIRED)
rif_add_plugin(KIND exporters NAME gltf SOURCES gltf.cpp)
target_link_libraries(rif_plugin_exporters_gltf PRIVATE TinyGLTF::TinyGLTF)
