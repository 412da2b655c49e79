add_executable(bench_console bench_console.cpp)
target_link_libraries(bench_console PRIVATE despin_console_net benchmark::benchmark despin_warnings)
# The console's share of a distributed run's wall time (runs the services: needs them built).
add_executable(bench_console_run bench_console_run.cpp)
target_link_libraries(bench_console_run PRIVATE despin_supervisor despin_service_kit despin_runs
                      benchmark::benchmark despin_warnings)
target_compile_definitions(bench_console_run PRIVATE DESPIN_SOURCE_DIR="${DESPIN_SOURCE_DIR}"
                           DESPIN_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(bench_console_run despin-twin despin-jitter despin-optimiser despin-tracer despin-console
                 despin-recorder)
# The derived Foxglove channels' cost per pulse against the copies the console makes anyway.
add_executable(bench_console_derived bench_console_derived.cpp)
target_link_libraries(bench_console_derived PRIVATE despin_foxglove despin_idl_fastdds fastrtps fastcdr
                      benchmark::benchmark despin_warnings)
