find_package(CLI11 REQUIRED)
add_executable(despin main.cpp cli_common.cpp cmd_check.cpp cmd_laser_budget.cpp cmd_pulse.cpp
               cmd_inspect_mesh.cpp cmd_run.cpp cmd_campaign.cpp cmd_compare.cpp
               cmd_report.cpp)
target_link_libraries(despin PRIVATE despin_mission despin_geometry despin_scenario despin_physics
                      CLI11::CLI11 despin_warnings)
target_compile_definitions(despin PRIVATE DESPIN_SOURCE_DIR="${DESPIN_SOURCE_DIR}")
# The distributed run (despin run --mode distributed) and the services live in one bin/ folder:
# the supervisor starts the despin-* binaries found beside despin.
target_link_libraries(despin PRIVATE despin_supervisor despin_mission_report)
set_target_properties(despin PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
