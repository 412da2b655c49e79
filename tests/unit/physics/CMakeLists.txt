despin_add_test(NAME test_physics
  SOURCES test_beam.cpp test_beam_sampling.cpp test_coupling.cpp test_laser_budget.cpp test_ou.cpp test_rigid_body.cpp
  LIBS despin_physics)
