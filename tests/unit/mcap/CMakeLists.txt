despin_add_test(NAME test_mcap
  SOURCES test_records.cpp test_writer_reader.cpp test_recover.cpp test_split.cpp test_corrupt_input.cpp
  LIBS despin_mcap)
# The recorder core over Cyclone DDS in one process (loopback profile, own domain ids).
despin_add_test(NAME test_ground SOURCES test_recorder.cpp LIBS despin_recorder)

# despin report's logic (services/despin/recorded_mission.*), over Fast DDS-serialized CDR.
despin_add_test(NAME test_mission_report SOURCES test_mission_report.cpp LIBS despin_recorded_mission)
