# The fast pulse cycle (docs/performance.md): ray samplings against a 200 000-ray reference, the fast
# cycle against the reference cycle over a DMSP revolution.
despin_add_test(NAME test_cycle
  SOURCES test_ray_sampling_accuracy.cpp test_fast_cycle.cpp
  LIBS despin_runs)
