add_executable(bench_distributed bench_distributed.cpp bench_realtime.cpp bench_machine_latency.cpp bench_security.cpp)
target_link_libraries(bench_distributed PRIVATE despin_supervisor despin_realtime despin_service_kit despin_runs
                      benchmark::benchmark despin_warnings)
target_compile_definitions(bench_distributed PRIVATE DESPIN_SOURCE_DIR="${DESPIN_SOURCE_DIR}"
                           DESPIN_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(bench_distributed despin despin-twin despin-jitter despin-optimiser despin-tracer despin-recorder)
