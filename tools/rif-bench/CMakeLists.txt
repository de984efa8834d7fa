find_package(benchmark REQUIRED)
add_executable(rif-bench rif_bench.cpp decomposition_bench.cpp fitters_bench.cpp baselines_bench.cpp solids_bench.cpp co_construction_bench.cpp render_bench.cpp cupboard_bench.cpp)
# fitters_bench.cpp runs every registered mesh cage fitter on configs/designs/*.obj (it uses the
# rif_plugins, include and RIF_SOURCE_DIR settings below as well).
target_link_libraries(rif-bench PRIVATE rif_framework benchmark::benchmark)
# decomposition_bench.cpp runs the decomposers.bipartite plugin on the fixtures under tests/data;
# baselines_bench.cpp runs the experiments of configs/ up to their decomposition (B1/B2, Table 2).
target_link_libraries(rif-bench PRIVATE rif_plugins)
target_include_directories(rif-bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(rif-bench PRIVATE RIF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
