# despin-replay (ground segment, Cyclone DDS): republishes an MCAP recording.
find_package(CLI11 REQUIRED)
if(NOT TARGET despin_ground)
  add_subdirectory(${DESPIN_SOURCE_DIR}/services/recorder ${CMAKE_BINARY_DIR}/services/recorder)
endif()
add_library(despin_replay STATIC replay.cpp)
target_include_directories(despin_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(despin_replay PUBLIC despin_ground PRIVATE despin_warnings)

add_executable(despin-replay main.cpp)
target_link_libraries(despin-replay PRIVATE despin_replay CLI11::CLI11 despin_warnings)
set_target_properties(despin-replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# despin_mission_report: `despin report FILE.mcap --out DIR` logic (Fast DDS types decode
# the recorded CDR; kept apart from the Cyclone-typed targets: both generate "despin.h").
add_library(despin_mission_report STATIC mission_report.cpp)
target_include_directories(despin_mission_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(despin_mission_report PUBLIC despin_mcap despin_mission despin_idl_fastdds PRIVATE despin_warnings)
