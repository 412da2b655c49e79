# The mission-scale response model and the whole de-spin (docs/forecast.md).
despin_add_test(NAME test_forecast
  SOURCES test_response_grid.cpp test_response_builder.cpp test_response_cache.cpp
          test_capture_run.cpp test_response_model.cpp test_lattice_choice.cpp
          test_spin_frame.cpp test_capture_stops.cpp test_tie_rings.cpp
          test_growing_lattices.cpp
  LIBS despin_forecast despin_runs despin_outputs)
# The model's error per component against exact windows on DMSP at the start, halved, near
# capture and at nutating states: ≈ 170 s of CPU (≈ 70 cells of 1 021 exact pulses, ≈ 36 000
# exact pulses; up to 245 s on the shared machine); ≈ 5 min of wall time at load 10 on the 2
# cores, hence the longer timeout.
despin_add_test(NAME test_forecast_error
  SOURCES test_forecast_error.cpp
  LIBS despin_forecast despin_runs despin_outputs
  TIMEOUT 1800)
