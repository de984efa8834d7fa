# interlocking.tiled: one free direction per type-level subgraph for sets of tileable parts.
rif_add_plugin(KIND interlocking NAME tiled SOURCES tiled.cpp type_search.cpp)
