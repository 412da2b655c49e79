# despin-recorder (ground segment, Cyclone DDS): records despin topics into MCAP.
# despin_ground: Cyclone topic table, QoS mirror and the Recorder core (also used by
# despin-replay and the tests).
find_package(CLI11 REQUIRED)
find_package(CycloneDDS REQUIRED)
if(NOT TARGET despin_mcap)
  add_subdirectory(${DESPIN_SOURCE_DIR}/common/mcap ${CMAKE_BINARY_DIR}/common/mcap)
endif()
add_library(despin_ground STATIC cyclone_topics.cpp recorder.cpp)
target_include_directories(despin_ground PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(despin_ground PRIVATE
  DESPIN_CYCLONE_DEFAULT_PROFILE="${DESPIN_SOURCE_DIR}/deploy/dds/cyclonedds-loopback.xml")
target_link_libraries(despin_ground PUBLIC despin_mcap despin_idl_cyclone CycloneDDS::ddsc PRIVATE despin_warnings)

add_executable(despin-recorder main.cpp)
target_link_libraries(despin-recorder PRIVATE despin_ground CLI11::CLI11 despin_warnings)
set_target_properties(despin-recorder PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
