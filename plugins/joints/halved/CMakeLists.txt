# joints.halved: halved (lap) joints between parts that cross or meet side by side.
rif_add_plugin(KIND joints NAME halved SOURCES halved.cpp)
