find_package(nlohmann_json REQUIRED)
add_executable(test_cli test_cli.cpp test_cli_bad_input.cpp)
target_link_libraries(test_cli PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json despin_mcap despin_warnings)
target_compile_definitions(test_cli PRIVATE DESPIN_BIN="$<TARGET_FILE:despin>"
                                            DESPIN_SOURCE_DIR="${DESPIN_SOURCE_DIR}")
add_dependencies(test_cli despin)
gtest_discover_tests(test_cli WORKING_DIRECTORY ${DESPIN_SOURCE_DIR} PROPERTIES TIMEOUT 120)
