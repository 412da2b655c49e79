add_executable(bench_trace bench_trace.cpp)
target_link_libraries(bench_trace PRIVATE despin_trace despin_geometry despin_scenario
                      despin_physics benchmark::benchmark despin_warnings)
target_compile_definitions(bench_trace PRIVATE DESPIN_SOURCE_DIR="${DESPIN_SOURCE_DIR}")
