# despin_service_kit: what every service process shares — the common flags, the scenario
# from --scenario or the latched announcement, RunControl, the heartbeat, stop signals and
# run_service<Service>() (the whole main()). Included as "kit/<file>.hpp".
find_package(CLI11 REQUIRED)
add_library(despin_service_kit STATIC service_shell.cpp stop_signals.cpp state_journal.cpp)
target_include_directories(despin_service_kit PUBLIC ${DESPIN_SOURCE_DIR}/services)
target_link_libraries(despin_service_kit PUBLIC despin_dds despin_wire despin_estimation despin_topology despin_scenario despin_log CLI11::CLI11
                      PRIVATE despin_warnings)
