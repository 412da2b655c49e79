# despin_dds: Fast DDS helpers for the onboard services (participant, typed writers and
# readers with QoS profiles by name, topic names, the loopback guard). No process logic.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)

# The type support every topic is created with (safe_type.hpp), alone so the DDS fuzz
# target links it without the participant code.
add_library(despin_dds_types STATIC safe_type.cpp)
target_include_directories(despin_dds_types PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_dds_types PUBLIC despin_idl_fastdds fastrtps fastcdr PRIVATE despin_warnings)

add_library(despin_dds STATIC
  endpoint.cpp
  interface_ready.cpp
  loopback_guard.cpp
  participant.cpp
  test_loss.cpp
  peer_names.cpp
)
target_include_directories(despin_dds PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_dds PUBLIC despin_dds_types despin_idl_fastdds despin_topology fastrtps fastcdr
                      PRIVATE despin_security despin_paths despin_warnings)
