# despin: the front door CLI. The distributed run (despin run --mode distributed) and the
# services live in one bin/ folder: the supervisor starts the despin-* binaries beside despin.
find_package(CLI11 REQUIRED)
# despin_recorded_mission: `despin report FILE.mcap` — a recording back into pulse records
# (Fast DDS types decode the recorded CDR; the pulse join builds the records).
add_library(despin_recorded_mission STATIC recorded_mission.cpp)
target_include_directories(despin_recorded_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(despin_recorded_mission PUBLIC despin_mcap despin_recorded_samples despin_runs despin_outputs
                      PRIVATE despin_warnings)

despin_add_program(NAME despin
  SOURCES main.cpp despin_cli.cpp cli_common.cpp cmd_check.cpp cmd_laser_budget.cpp cmd_pulse.cpp
          cmd_inspect_mesh.cpp cmd_run.cpp cmd_run_capture.cpp cmd_campaign.cpp cmd_compare.cpp cmd_report.cpp
          cmd_topology.cpp
  LIBS despin_supervisor despin_recorded_mission despin_studies despin_outputs despin_runs despin_security
       despin_topology despin_paths despin_geometry despin_scenario despin_physics CLI11::CLI11)
