despin_add_test(NAME test_mission
  SOURCES test_mission_summary.cpp test_cores.cpp test_inproc_run.cpp test_output_files.cpp
  LIBS despin_mission)
