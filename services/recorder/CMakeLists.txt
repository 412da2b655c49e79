# despin-recorder (ground segment, Cyclone DDS): records despin topics into MCAP.
# despin_recorder: the Recorder core (also used by the tests and bench/mcap).
find_package(CLI11 REQUIRED)
add_library(despin_recorder STATIC recorder.cpp recorded_derived.cpp)
target_include_directories(despin_recorder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(despin_recorder PUBLIC despin_mcap despin_cyclone despin_foxglove_scene PRIVATE despin_warnings)
despin_add_program(NAME despin-recorder SOURCES main.cpp recorder_cli.cpp LIBS despin_recorder CLI11::CLI11)
