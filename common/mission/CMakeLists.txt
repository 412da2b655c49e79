# common/mission: five rooms, each a library, dependencies one way
# (docs/architecture.md, "layers"):
#   cores       the pulse-cycle cores and their configs from the scenario (no DDS, no I/O)
#   estimation  the twin's estimator and measurement files           -> cores
#   runs        the pulse join, the in-process open and closed loops  -> estimation, cores
#   outputs     summary, pulses.csv, resync.csv, plots                -> runs
#   studies     campaigns and target comparisons                      -> outputs, runs
find_package(nlohmann_json REQUIRED)

add_library(despin_mission_cores STATIC
  cores/twin_core.cpp cores/jitter_core.cpp cores/plant_core.cpp cores/target_model.cpp
  cores/beam_steering.cpp cores/firing_chain.cpp cores/core_configs.cpp cores/mission_forecaster.cpp)
target_include_directories(despin_mission_cores PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_mission_cores
  PUBLIC despin_physics despin_geometry despin_trace despin_optimise despin_scenario
  PRIVATE despin_warnings)

add_library(despin_estimation STATIC
  estimation/twin_estimator.cpp estimation/estimator_config.cpp estimation/estimate_figures.cpp
  estimation/measurement_csv.cpp)
target_link_libraries(despin_estimation PUBLIC despin_mission_cores PRIVATE despin_warnings)

add_library(despin_runs STATIC
  runs/pulse_join.cpp runs/resync_record.cpp runs/map_pictures_at.cpp runs/inproc_run.cpp
  runs/closed_loop_run.cpp runs/pulse_sources.cpp runs/capture_run.cpp runs/exact_window.cpp
  runs/response_model.cpp)
target_link_libraries(despin_runs PUBLIC despin_estimation despin_mission_cores despin_forecast
                      PRIVATE despin_warnings)

add_library(despin_outputs STATIC
  outputs/mission_summary.cpp outputs/mission_outputs.cpp outputs/resync_outputs.cpp
  outputs/capture_outputs.cpp)
target_link_libraries(despin_outputs PUBLIC despin_runs nlohmann_json::nlohmann_json
                      PRIVATE despin_plot despin_warnings)

add_library(despin_studies STATIC studies/campaign.cpp studies/compare.cpp)
target_link_libraries(despin_studies PUBLIC despin_outputs despin_runs
                      PRIVATE despin_plot TBB::tbb despin_warnings)
