# despin_forecast: the mission-scale response model (issue 13, deliverable 2): the optimal-aim
# pulse response tabulated over the view direction in the body frame, built from the real
# optimiser and tracer. No DDS, no scenario parsing.
add_library(despin_forecast STATIC
  response_grid.cpp
  response_builder.cpp
)
target_include_directories(despin_forecast PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_forecast PUBLIC despin_optimise despin_trace despin_physics
                      PRIVATE despin_warnings)
