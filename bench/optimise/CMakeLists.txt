add_executable(bench_optimise bench_optimise.cpp)
target_link_libraries(bench_optimise PRIVATE despin_optimise despin_trace despin_geometry
                      despin_scenario despin_physics TBB::tbb benchmark::benchmark
                      despin_warnings)
target_compile_definitions(bench_optimise PRIVATE DESPIN_SOURCE_DIR="${DESPIN_SOURCE_DIR}")
