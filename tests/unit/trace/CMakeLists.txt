despin_add_test(NAME test_trace
  SOURCES
    trace_test_support.cpp
    test_flat_plate.cpp
    test_incidence_and_shapes.cpp
    test_frames_and_determinism.cpp
  LIBS despin_trace despin_geometry despin_physics)
