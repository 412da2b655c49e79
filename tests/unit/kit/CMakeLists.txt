# The service kit driven through real services' ports in one process (service_tester.hpp).
despin_add_test(NAME test_kit SOURCES test_kit.cpp
  LIBS despin_jitter_service despin_tracer_service despin_twin_service despin_service_kit)
