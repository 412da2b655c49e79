# The service kit driven through real services' ports in one process (service_tester.hpp).
despin_add_test(NAME test_kit SOURCES test_kit.cpp
  LIBS despin_jitter_service despin_tracer_service despin_twin_service despin_service_kit)
# The journals a restarted plant or closed-loop twin replays (docs/faults.md).
despin_add_test(NAME test_state_journal SOURCES test_state_journal.cpp
  LIBS despin_plant_service despin_twin_service despin_service_kit)
# Their domains shift with the build's offset, as the integration tests' do.
target_compile_definitions(test_kit PRIVATE DESPIN_TEST_DOMAIN_OFFSET=${DESPIN_TEST_DOMAIN_OFFSET})
