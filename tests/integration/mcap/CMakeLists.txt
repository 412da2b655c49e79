# Ground-segment integration tests: Fast DDS publishers (dds_peer) to the Cyclone
# recorder, crash + recover, replay round trip, and the independent Node.js reader.
add_executable(mcap_dds_peer dds_peer.cpp)
target_link_libraries(mcap_dds_peer PRIVATE despin_dds despin_mcap despin_warnings)
set_target_properties(mcap_dds_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(NODE node)
set(_reader ${DESPIN_SOURCE_DIR}/tests/mcap-reader)
set(_node_check "")
if(NODE AND EXISTS ${_reader}/node_modules/@mcap/core)
  set(_node_check "${NODE} ${_reader}/check-mcap.mjs")
endif()

function(despin_mcap_test script domain_in_tree)
  set(name integration_mcap_${script})
  math(EXPR domain "${domain_in_tree} + ${DESPIN_TEST_DOMAIN_OFFSET}")
  add_test(NAME ${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_${script}.sh ${CMAKE_BINARY_DIR}/bin ${DESPIN_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "DESPIN_DOMAIN_ID=${domain};CYCLONEDDS_URI=file://${DESPIN_SOURCE_DIR}/deploy/dds/cyclonedds-loopback.xml;FASTRTPS_DEFAULT_PROFILES_FILE=${DESPIN_SOURCE_DIR}/deploy/dds/fastdds-loopback.xml;DESPIN_NODE_CHECK=${_node_check}"
    TIMEOUT 180 LABELS "integration;mcap" WORKING_DIRECTORY ${DESPIN_SOURCE_DIR})
endfunction()

despin_mcap_test(cross_vendor 181)
despin_mcap_test(crash_recover 182)
despin_mcap_test(replay_roundtrip 183)
