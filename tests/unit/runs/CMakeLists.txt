despin_add_test(NAME test_runs
  SOURCES test_pulse_join.cpp test_closed_loop.cpp test_beam_steering.cpp test_measurement_csv.cpp
  LIBS despin_runs)
