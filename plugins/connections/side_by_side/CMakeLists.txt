# connections.side_by_side: cells of a tiled cupboard put next to each other along x.
rif_add_plugin(KIND connections NAME side_by_side SOURCES side_by_side.cpp)
