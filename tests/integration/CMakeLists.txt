# Multi-process tests over DDS (docs/architecture.md): each test starts its own processes on a domain id
# of its own, over the loopback profile only, and cleans them up whatever happens (lib.sh).
set(_env
  "FASTRTPS_DEFAULT_PROFILES_FILE=${DESPIN_SOURCE_DIR}/deploy/dds/fastdds-loopback.xml"
  "DESPIN_SERVICE_DIR=${CMAKE_BINARY_DIR}/bin"
  "CYCLONEDDS_URI=file://${DESPIN_SOURCE_DIR}/deploy/dds/cyclonedds-loopback.xml")
find_program(NODE node)
if(NODE AND EXISTS ${DESPIN_SOURCE_DIR}/tests/mcap-reader/node_modules/@mcap/core)
  list(APPEND _env "DESPIN_NODE_CHECK=${NODE} ${DESPIN_SOURCE_DIR}/tests/mcap-reader/check-mcap.mjs")
endif()
if(NODE AND EXISTS ${DESPIN_SOURCE_DIR}/tests/console/node_modules/@foxglove/ws-protocol)
  list(APPEND _env "DESPIN_CONSOLE_NODE=${NODE}")
  set(DESPIN_CONSOLE_NODE_TESTS TRUE)
else()
  message(STATUS "node or tests/console/node_modules missing (deploy/install-deps.sh): console tests not registered")
endif()
set(_bin ${CMAKE_BINARY_DIR}/bin)
set(_deps despin despin-twin despin-jitter despin-optimiser despin-tracer despin-plant despin-recorder despin-replay despin-console)

function(despin_integration_test script domain_in_tree timeout)
  set(name integration_${script})
  math(EXPR domain "${domain_in_tree} + ${DESPIN_TEST_DOMAIN_OFFSET}")
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_${script}.sh ${_bin} ${DESPIN_SOURCE_DIR}
           WORKING_DIRECTORY ${DESPIN_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${_env};DESPIN_DOMAIN_ID=${domain}"
                       TIMEOUT ${timeout} LABELS integration)
  if(ARGN)
    set_tests_properties(${name} PROPERTIES ${ARGN})
  endif()
endfunction()

despin_integration_test(identity 171 300)
despin_integration_test(identity_pointing 175 300)
despin_integration_test(identity_fast 177 300)
despin_integration_test(record_report 176 300)
# Wall-clock paced: alone on the machine (RUN_SERIAL) so other tests do not steal its slots.
despin_integration_test(realtime 172 120 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
despin_integration_test(tracer_restart 173 300)
despin_integration_test(failures 174 180)
# Ground segment (Cyclone DDS recorder/replay, MCAP) tests.
add_subdirectory(mcap)
despin_integration_test(closed_loop 196 300)
# The twin's MissionForecast recorded and converging with k̂ (closed loop, ≈ 30 s).
despin_integration_test(forecast 201 300)
# despin run --until-capture: cache, exact window, Ctrl-C, damaged cache (in process, ≈ 1 min).
despin_integration_test(capture 198 300)
# Ctrl-C during a response-cell build: run and compare end at 130, nothing cached (in process, ≈ 20 s).
despin_integration_test(capture_interrupt 194 300)
# compare --until-capture: exact or model per target, capture.md/csv (in process, ≈ 20 s).
despin_integration_test(compare_capture 195 300)
despin_integration_test(install 197 600)  # a secure distributed run since secure became the default
# DDS Security (docs/security.md): secure run identical to the plain one and fully recorded,
# bad certificates refused at start, an injector without credentials or permission ignored.
add_executable(security_injector security_injector.cpp)
target_link_libraries(security_injector PRIVATE despin_dds despin_warnings)
set_target_properties(security_injector PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
despin_integration_test(security 190 600)
# Two test hosts of network namespaces (deploy/hosts/, docs/hil.md): need root; skipped (exit 77,
# with the reason) where ip netns is not permitted.
despin_integration_test(hosts 178 300 SKIP_RETURN_CODE 77)
despin_integration_test(hosts_outage 179 300 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
despin_integration_test(hosts_loss 180 400 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# 100 Hz for 60 s, recording on: one host, and split over the two test hosts.
despin_integration_test(realtime_100hz 187 150 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# Split: the tracer and the recorder on the ground host. It was kept out while its ground tracer
# sometimes discovered nobody: a Fast DDS participant started before its veth end was RUNNING
# has no socket (docs/hil.md); the rig now starts on running links and a participant waits.
despin_integration_test(hosts_realtime_100hz 188 200 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# That cause, forced: the tracer started on a ground interface without carrier for 2 s.
despin_integration_test(hosts_late_interface 193 120 SKIP_RETURN_CODE 77)
# The operator console (docs/console.md): its Foxglove WebSocket feed equals the recording.
if(DESPIN_CONSOLE_NODE_TESTS)
  despin_integration_test(console_feed 185 300)
  # The derived Foxglove channels (FrameTransform, SceneUpdate, Log), live and recorded.
  despin_integration_test(console_derived 184 150)
  # The operator page in headless Debian Chromium (puppeteer-core, no browser download).
  find_program(DESPIN_CHROMIUM chromium PATHS /usr/bin NO_DEFAULT_PATH)
  if(DESPIN_CHROMIUM)
    despin_integration_test(console_page 186 300)
    # The operator's commands: token, 401, PAUSE/RESUME, HOLD FIRE, STOP (docs/console.md).
    despin_integration_test(console_commands 200 300)
    # The operator's alarms: a frozen service raised, acknowledged from the page, recorded.
    despin_integration_test(console_alarms 202 300)
  else()
    message(STATUS "/usr/bin/chromium missing (deploy/install-deps.sh): integration_console_page not registered")
  endif()
endif()

# Validation at every subscriber on a plain domain (docs/security.md): a peer with a real
# process's name publishing NaN, far-ahead and wrong-target samples is refused, counted, and
# pulses.csv is identical to the clean run.
add_executable(validation_injector validation_injector.cpp)
target_link_libraries(validation_injector PRIVATE despin_dds despin_warnings)
set_target_properties(validation_injector PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
despin_integration_test(validation 199 300)
# Process faults (docs/faults.md): kill -9 and restart, SIGSTOP, the supervisor killed.
despin_integration_test(process_faults 170 600)
# kill -STOP 5 s of every service in turn and of the supervisor, in one lockstep run (docs/faults.md).
despin_integration_test(process_freezes 203 240)
# kill -9 and restart of despin-plant and of the closed-loop twin, the plant frozen 5 s: the
# closed lockstep loop resumes from their journals, byte-identical (docs/faults.md).
despin_integration_test(closed_loop_restart 189 240)
