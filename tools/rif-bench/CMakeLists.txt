find_package(benchmark REQUIRED)
add_executable(rif-bench rif_bench.cpp)
target_link_libraries(rif-bench PRIVATE rif_framework benchmark::benchmark)
