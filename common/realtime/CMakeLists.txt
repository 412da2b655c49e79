# despin_realtime: the machine's own wakeup latency beside a real-time run, and which deadline
# misses coincide with its stalls (docs/hil.md). No DDS.
add_library(despin_realtime STATIC latency_probe.cpp stall_coincidence.cpp rt_processes.cpp)
target_include_directories(despin_realtime PUBLIC ${DESPIN_SOURCE_DIR}/common)
find_package(Threads REQUIRED)
target_link_libraries(despin_realtime PUBLIC Threads::Threads PRIVATE despin_warnings)
