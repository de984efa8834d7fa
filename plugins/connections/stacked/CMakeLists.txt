# connections.stacked: cells of a tiled cupboard put on top of each other.
rif_add_plugin(KIND connections NAME stacked SOURCES stacked.cpp)
