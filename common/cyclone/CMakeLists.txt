# despin_cyclone: the ground segment's Cyclone DDS 0.10 (C API) view of despin's topics —
# the topology's topics bound to their idlc descriptors, the QoS mirror of the onboard
# profiles, a participant bound to loopback by default, with DDS Security on request, and the
# raw-CDR readers of the recorder and the console.
find_package(CycloneDDS REQUIRED)
find_path(DESPIN_CYCLONE_SECURITY_PLUGIN_DIR libdds_security_auth.so
          PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}
          DOC "folder of Cyclone DDS's libdds_security_{auth,ac,crypto}.so")
if(NOT DESPIN_CYCLONE_SECURITY_PLUGIN_DIR)
  message(FATAL_ERROR "Cyclone DDS security plugins (libdds_security_auth.so) not found: install libddsc0debian")
endif()
add_library(despin_cyclone STATIC cyclone_topics.cpp cyclone_security.cpp discovery_nudger.cpp raw_sample_readers.cpp ready_fd.cpp)
target_include_directories(despin_cyclone PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_compile_definitions(despin_cyclone PRIVATE
                           DESPIN_CYCLONE_SECURITY_PLUGIN_DIR="${DESPIN_CYCLONE_SECURITY_PLUGIN_DIR}")
target_link_libraries(despin_cyclone PUBLIC despin_idl_cyclone despin_security CycloneDDS::ddsc
                      PRIVATE despin_topology despin_paths despin_warnings)
