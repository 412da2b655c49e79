# despin-console's network side without DDS: the Foxglove protocol messages, the page's file
# resolution, the HTTP/WebSocket server over loopback with Boost.Beast clients, and the
# operator's command token, request and run-state rules.
despin_add_test(NAME test_console SOURCES test_foxglove_protocol.cpp test_history.cpp test_http_files.cpp test_ws_server.cpp
                test_operator_commands.cpp test_playback_parameters.cpp
                LIBS despin_console_net)
# The alarm rules (no DDS): limits from the scenario, raise / acknowledge / clear.
despin_add_test(NAME test_console_alarms SOURCES test_alarm_rules.cpp LIBS despin_console_alarms)
