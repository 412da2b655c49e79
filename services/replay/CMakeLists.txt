# despin-replay (ground segment, Cyclone DDS): republishes an MCAP recording.
find_package(CLI11 REQUIRED)
add_library(despin_replay STATIC replay.cpp)
target_include_directories(despin_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(despin_replay PUBLIC despin_mcap despin_cyclone PRIVATE despin_warnings)
despin_add_program(NAME despin-replay SOURCES main.cpp replay_cli.cpp LIBS despin_replay CLI11::CLI11)
