# despin_supervisor: the distributed run of `despin run --mode distributed`, in small parts:
# ProcessGroup (children), RecorderProcess, ConsoleProcess, RunMonitor (the domain), run_report (figures).
add_library(despin_supervisor STATIC distributed_run.cpp ground_participant_indices.cpp process_group.cpp recorder_process.cpp console_process.cpp
            run_monitor.cpp run_monitor_heartbeats.cpp run_report.cpp child_process.cpp latency_stats.cpp host_placement.cpp run_recording.cpp operator_stop.cpp lost_aims.cpp ready_pipe.cpp handshake_order.cpp
            machine_latency.cpp)
target_include_directories(despin_supervisor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(despin_supervisor PUBLIC despin_service_kit despin_runs despin_estimation despin_recorded_samples despin_realtime
                      PRIVATE despin_topology despin_security despin_warnings)
