find_package(embree 3 REQUIRED)
add_executable(bench_inproc bench_inproc.cpp)
target_link_libraries(bench_inproc PRIVATE despin_runs embree benchmark::benchmark despin_warnings)
target_compile_definitions(bench_inproc PRIVATE DESPIN_SOURCE_DIR="${DESPIN_SOURCE_DIR}")
# bench_model: a response-model pulse against an exact fast-cycle pulse (docs/forecast.md).
add_executable(bench_model bench_model.cpp)
target_link_libraries(bench_model PRIVATE despin_runs benchmark::benchmark despin_warnings)
target_compile_definitions(bench_model PRIVATE DESPIN_SOURCE_DIR="${DESPIN_SOURCE_DIR}")
