# cage_fitters.plane_grid: boxes fitted to design meshes through a grid of extracted planes.
rif_add_plugin(KIND cage_fitters NAME plane_grid SOURCES plane_grid.cpp)
