add_subdirectory(supervisor)
add_subdirectory(twin)
add_subdirectory(jitter)
add_subdirectory(optimiser)
add_subdirectory(tracer)
# Ground segment on Cyclone DDS.
add_subdirectory(recorder)
add_subdirectory(replay)
add_subdirectory(despin)
add_subdirectory(plant)
# Multi-process integration tests of the services (tests/integration/, run by ctest).
if(DESPIN_BUILD_TESTS AND EXISTS ${DESPIN_SOURCE_DIR}/tests/integration/CMakeLists.txt)
  add_subdirectory(${DESPIN_SOURCE_DIR}/tests/integration ${CMAKE_BINARY_DIR}/tests/integration)
endif()
