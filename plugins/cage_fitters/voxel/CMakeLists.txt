# cage_fitters.voxel: boxes fitted to design meshes through a uniform voxel grid.
rif_add_plugin(KIND cage_fitters NAME voxel SOURCES voxel.cpp)
