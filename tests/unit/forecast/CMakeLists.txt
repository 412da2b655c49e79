# The mission-scale response model (docs/forecast.md).
despin_add_test(NAME test_forecast
  SOURCES test_response_grid.cpp test_response_builder.cpp test_response_cache.cpp
  LIBS despin_forecast despin_runs)
