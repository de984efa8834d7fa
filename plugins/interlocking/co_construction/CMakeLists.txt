# interlocking.co_construction: the paper's co-construction of compatible joints (section 6.3).
rif_add_plugin(KIND interlocking NAME co_construction SOURCES co_construction.cpp)
