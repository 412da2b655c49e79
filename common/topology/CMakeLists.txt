# despin_topology: deploy/topology/despin.topology (schema topology.proto), embedded at
# configure time, parsed and checked once at start; queries for the supervisor, the kit, the
# recorder and the MCAP schemas; the generated launch file and docs tables.
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/gen/topology)
file(MAKE_DIRECTORY ${_gen})
protobuf_generate(
  LANGUAGE cpp
  PROTOS ${CMAKE_CURRENT_SOURCE_DIR}/topology.proto
  PROTOC_OUT_DIR ${_gen}
  OUT_VAR _topology_proto_srcs)
add_library(despin_topology_proto STATIC ${_topology_proto_srcs})
target_include_directories(despin_topology_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/gen)
target_link_libraries(despin_topology_proto PUBLIC protobuf::libprotobuf)

set(_file ${DESPIN_SOURCE_DIR}/deploy/topology/despin.topology)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_file})
file(READ ${_file} DESPIN_TOPOLOGY_TEXT)
configure_file(topology_text.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded/topology_text.hpp @ONLY)

add_library(despin_topology STATIC topology.cpp topology_docs.cpp topology_security.cpp)
target_include_directories(despin_topology PUBLIC ${DESPIN_SOURCE_DIR}/common
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/embedded)
target_link_libraries(despin_topology PUBLIC despin_topology_proto PRIVATE despin_warnings)
