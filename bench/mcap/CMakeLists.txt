add_executable(bench_mcap bench_mcap.cpp)
target_link_libraries(bench_mcap PRIVATE despin_recorder despin_mcap despin_paths benchmark::benchmark despin_warnings)
target_compile_definitions(bench_mcap PRIVATE DESPIN_SOURCE_DIR="${DESPIN_SOURCE_DIR}")
