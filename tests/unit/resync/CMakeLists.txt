despin_add_test(NAME test_resync
  SOURCES test_twin_estimator.cpp test_closed_loop.cpp
  LIBS despin_mission)
