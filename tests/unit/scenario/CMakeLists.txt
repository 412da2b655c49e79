despin_add_test(NAME test_scenario
  SOURCES
    test_reference_scenario.cpp
    test_defaults_and_hash.cpp
    test_scenario_errors.cpp
    test_overrides.cpp
    test_material_library.cpp
    test_profile_table.cpp
    test_load_bounds.cpp
  LIBS despin_scenario GTest::gmock)
