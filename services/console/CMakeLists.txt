# despin-console (ground segment, Cyclone DDS): the Foxglove WebSocket feed and the operator
# page. Boost.Beast (Debian libboost-dev, header-only) carries HTTP and WebSocket framing.
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json REQUIRED)
# despin_console_net: the protocol, the page's files and the server, no DDS (unit-tested alone).
add_library(despin_console_net STATIC foxglove_protocol.cpp history.cpp http_files.cpp ws_server.cpp
            command_token.cpp operator_commands.cpp playback_parameters.cpp)
target_include_directories(despin_console_net PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(despin_console_net PUBLIC Boost::headers nlohmann_json::nlohmann_json PRIVATE despin_warnings)
# despin_console_alarms: the alarm rules from the scenario's limits, no DDS (unit-tested alone).
add_library(despin_console_alarms STATIC alarm_rules.cpp)
target_include_directories(despin_console_alarms PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_console_alarms PUBLIC despin_scenario_proto PRIVATE despin_warnings)
# despin_console: the DDS side (raw CDR readers of the topology's topics) feeding the server.
add_library(despin_console STATIC console.cpp derived_feed.cpp mcap_playback.cpp run_commands.cpp alarm_watch.cpp
            run_participants.cpp)
target_link_libraries(despin_console PUBLIC despin_console_net despin_console_alarms despin_cyclone despin_mcap despin_foxglove_scene
                      PRIVATE despin_topology despin_warnings)
despin_add_program(NAME despin-console SOURCES main.cpp console_cli.cpp own_threads.cpp
                   LIBS despin_console despin_paths despin_security CLI11::CLI11)
