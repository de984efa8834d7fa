# exporters.cages: each design's cages as YAML (with contacts) and OBJ.
rif_add_plugin(KIND exporters NAME cages SOURCES cages.cpp)
