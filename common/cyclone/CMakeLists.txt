# despin_cyclone: the ground segment's Cyclone DDS 0.10 (C API) view of despin's topics —
# the topology's topics bound to their idlc descriptors, the QoS mirror of the onboard
# profiles, a participant bound to loopback by default.
find_package(CycloneDDS REQUIRED)
add_library(despin_cyclone STATIC cyclone_topics.cpp)
target_include_directories(despin_cyclone PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_cyclone PUBLIC despin_idl_cyclone CycloneDDS::ddsc
                      PRIVATE despin_topology despin_paths despin_warnings)
