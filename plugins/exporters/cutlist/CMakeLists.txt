# exporters.cutlist: fabrication/cutlist.csv (one row per common part) and fabrication/joints.csv
# (one row per half joint) from the "plan" artifact.
rif_add_plugin(KIND exporters NAME cutlist SOURCES cutlist.cpp)
