find_package(CLI11 REQUIRED)
add_executable(despin main.cpp cli_common.cpp cmd_check.cpp cmd_laser_budget.cpp cmd_pulse.cpp
               cmd_inspect_mesh.cpp cmd_run.cpp)
target_link_libraries(despin PRIVATE despin_mission despin_geometry despin_scenario despin_physics
                      CLI11::CLI11 despin_warnings)
target_compile_definitions(despin PRIVATE DESPIN_SOURCE_DIR="${DESPIN_SOURCE_DIR}")
