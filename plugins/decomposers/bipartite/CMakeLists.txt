# decomposers.bipartite: co-decomposition on dynamic bipartite graphs (paper section 4).
rif_add_plugin(KIND decomposers NAME bipartite SOURCES bipartite.cpp engine.cpp layout.cpp postprocess.cpp)
# The randomized runs go through TBB (the framework links it privately, so ask for it here).
target_link_libraries(rif_plugin_decomposers_bipartite PUBLIC TBB::tbb)
