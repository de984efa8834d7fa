# interlocking.random_b2: the paper's baseline B2 (section 7), one random Eq. 3 solution per subgraph.
rif_add_plugin(KIND interlocking NAME random_b2 SOURCES random_b2.cpp)
