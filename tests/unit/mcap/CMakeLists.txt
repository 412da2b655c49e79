# common/CMakeLists.txt may not list mcap yet: add it from here when nobody else did.
if(NOT TARGET despin_mcap)
  add_subdirectory(${DESPIN_SOURCE_DIR}/common/mcap ${CMAKE_BINARY_DIR}/common/mcap)
endif()
despin_add_test(NAME test_mcap
  SOURCES test_records.cpp test_writer_reader.cpp test_recover.cpp test_split.cpp
  LIBS despin_mcap)
# services/CMakeLists.txt may not list the ground segment yet: add it from here when not.
if(NOT TARGET despin-recorder)
  add_subdirectory(${DESPIN_SOURCE_DIR}/services/recorder ${CMAKE_BINARY_DIR}/services/recorder)
endif()
# The recorder core over Cyclone DDS in one process (loopback profile, own domain ids).
despin_add_test(NAME test_ground SOURCES test_recorder.cpp LIBS despin_ground)

if(NOT TARGET despin-replay)
  add_subdirectory(${DESPIN_SOURCE_DIR}/services/replay ${CMAKE_BINARY_DIR}/services/replay)
endif()
# despin report's logic (services/replay/mission_report.*), over Fast DDS-serialized CDR.
despin_add_test(NAME test_mission_report SOURCES test_mission_report.cpp LIBS despin_mission_report)
# tests/integration/CMakeLists.txt does not glob subfolders: add the ground-segment tests.
if(NOT TARGET mcap_dds_peer)
  add_subdirectory(${DESPIN_SOURCE_DIR}/tests/integration/mcap ${CMAKE_BINARY_DIR}/tests/integration/mcap)
endif()
