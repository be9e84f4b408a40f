find_package(benchmark REQUIRED)
add_executable(bench_lattice lattice_gbench.cpp)
target_link_libraries(bench_lattice PRIVATE rbcx_perf benchmark::benchmark)
rbcx_target_defaults(bench_lattice)

add_executable(bench_membrane membrane_gbench.cpp)
target_link_libraries(bench_membrane PRIVATE rbcx_membrane benchmark::benchmark)
rbcx_target_defaults(bench_membrane)
