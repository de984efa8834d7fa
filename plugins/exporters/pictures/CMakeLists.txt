# exporters.pictures: a PNG picture of each design assembled and exploded, rendered offscreen.
rif_add_plugin(KIND exporters NAME pictures SOURCES pictures.cpp)
