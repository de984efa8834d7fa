# exporters.laser: stacked-sheet laser cutting files (fabrication/laser/*.svg) from "plan" and
# "solids".
rif_add_plugin(KIND exporters NAME laser SOURCES laser.cpp)
