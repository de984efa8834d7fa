# generators.cupboard: extensible cupboards from tileable boards, laid out in YAML.
rif_add_plugin(KIND generators NAME cupboard SOURCES cupboard.cpp layouts.cpp)
