# exporters.instructions: per design, assembly steps (the disassembly reversed) and an exploded
# view, from the "plan" artifact.
rif_add_plugin(KIND exporters NAME instructions SOURCES instructions.cpp)
