# despin_service_kit: what every service process shares (flags, scenario from the latched
# announcement, run control, heartbeat, stop signals, core <-> IDL conversions).
# despin_supervisor: the distributed run of `despin run --mode distributed`.
find_package(CLI11 REQUIRED)
add_library(despin_service_kit STATIC service_shell.cpp stop_signals.cpp wire_convert.cpp)
target_include_directories(despin_service_kit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(despin_service_kit PUBLIC despin_dds despin_mission despin_scenario CLI11::CLI11
                      PRIVATE despin_warnings)

add_library(despin_supervisor STATIC distributed_run.cpp child_process.cpp latency_stats.cpp)
target_include_directories(despin_supervisor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(despin_supervisor PUBLIC despin_service_kit despin_mission PRIVATE despin_warnings)
