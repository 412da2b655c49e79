# despin_forecast: the mission-scale response model (docs/forecast.md): the optimal-aim
# pulse response tabulated over the view direction in the body frame, built from the real
# optimiser and tracer, and its on-disk cache. No DDS, no scenario parsing (despin_scenario only
# for its FNV-1a hash).
add_library(despin_forecast STATIC
  response_grid.cpp
  response_builder.cpp
  response_cache.cpp
)
target_include_directories(despin_forecast PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_forecast PUBLIC despin_optimise despin_trace despin_physics
                      PRIVATE despin_scenario despin_warnings)
