# test_dds: despin_dds over the loopback profile (deploy/dds/fastdds-loopback.xml).
if(NOT TARGET despin_dds)
  return()  # common/dds not added to this build (yet)
endif()
# The second process of the cross-process test.
add_executable(dds_echo_peer dds_echo_peer.cpp)
target_link_libraries(dds_echo_peer PRIVATE despin_dds despin_warnings)

despin_add_test(NAME test_dds SOURCES test_dds.cpp test_loopback_guard.cpp test_safe_type.cpp test_writer_filter.cpp test_test_loss.cpp test_interface_ready.cpp
                LIBS despin_dds)
add_dependencies(test_dds dds_echo_peer)
target_compile_definitions(test_dds PRIVATE DDS_ECHO_PEER="$<TARGET_FILE:dds_echo_peer>")
