despin_add_test(NAME test_resync
  SOURCES test_twin_estimator.cpp test_closed_loop.cpp test_measurement_csv.cpp
  LIBS despin_mission)
