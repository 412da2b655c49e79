# common/CMakeLists.txt may not list mcap yet: add it from here when nobody else did.
if(NOT TARGET despin_mcap)
  add_subdirectory(${DESPIN_SOURCE_DIR}/common/mcap ${CMAKE_BINARY_DIR}/common/mcap)
endif()
despin_add_test(NAME test_mcap
  SOURCES test_records.cpp test_writer_reader.cpp test_recover.cpp test_split.cpp
  LIBS despin_mcap)
