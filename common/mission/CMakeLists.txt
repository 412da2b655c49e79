find_package(nlohmann_json REQUIRED)
add_library(despin_mission STATIC
  twin_core.cpp jitter_core.cpp target_model.cpp core_configs.cpp inproc_run.cpp
  mission_summary.cpp mission_outputs.cpp campaign.cpp firing_chain.cpp beam_steering.cpp compare.cpp
  twin_estimator.cpp plant_core.cpp resync_outputs.cpp measurement_csv.cpp)
target_include_directories(despin_mission PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_mission
  PUBLIC despin_physics despin_geometry despin_trace despin_optimise despin_scenario
         nlohmann_json::nlohmann_json
  PRIVATE despin_plot TBB::tbb despin_warnings)
