despin_add_test(NAME test_catalogue
  SOURCES test_beam_steering.cpp test_catalogue_targets.cpp test_compare.cpp
  LIBS despin_mission)
