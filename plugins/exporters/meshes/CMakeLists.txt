# exporters.meshes: every common part with its joint geometry (the "solids" artifact) as STL,
# each design's placed parts as STL and one coloured OBJ.
rif_add_plugin(KIND exporters NAME meshes SOURCES meshes.cpp)
