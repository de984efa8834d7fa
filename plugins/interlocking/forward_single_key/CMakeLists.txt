# interlocking.forward_single_key: forward LIG construction with one global key (Fu et al. 2015).
rif_add_plugin(KIND interlocking NAME forward_single_key SOURCES forward_single_key.cpp)
