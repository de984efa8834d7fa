# interlocking.random_b1: the paper's baseline B1 (section 7), a random direction per half joint.
rif_add_plugin(KIND interlocking NAME random_b1 SOURCES random_b1.cpp)
