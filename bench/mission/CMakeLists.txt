find_package(embree 3 REQUIRED)
add_executable(bench_inproc bench_inproc.cpp)
target_link_libraries(bench_inproc PRIVATE despin_runs embree benchmark::benchmark despin_warnings)
target_compile_definitions(bench_inproc PRIVATE DESPIN_SOURCE_DIR="${DESPIN_SOURCE_DIR}")
