# exporters.decomposition: the co-decomposition as decomposition.yaml and decomposition.md.
rif_add_plugin(KIND exporters NAME decomposition SOURCES decomposition.cpp)
