# cage_fitters.yaml: designs given directly as cages in YAML files.
rif_add_plugin(KIND cage_fitters NAME yaml SOURCES yaml.cpp)
