# despin_scenario: the scenario and material-library schemas (protobuf text format),
# loading, overrides, defaults and validation (DESIGN §4 "Scenario").

# Generated code lives in its own target so despin's warning flags do not apply to it.
# Output goes to <build>/gen/scenario/ so it is included as "scenario/scenario.pb.h".
set(_scenario_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen/scenario)
file(MAKE_DIRECTORY ${_scenario_gen_dir})
protobuf_generate(
  LANGUAGE cpp
  PROTOS ${CMAKE_CURRENT_SOURCE_DIR}/scenario.proto ${CMAKE_CURRENT_SOURCE_DIR}/materials.proto
  PROTOC_OUT_DIR ${_scenario_gen_dir}
  OUT_VAR _scenario_proto_srcs)
add_library(despin_scenario_proto STATIC ${_scenario_proto_srcs})
target_include_directories(despin_scenario_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/gen)
target_link_libraries(despin_scenario_proto PUBLIC protobuf::libprotobuf)

add_library(despin_scenario STATIC
  scenario_error.cpp
  field_units.cpp
  finite_check.cpp
  text_file.cpp
  override.cpp
  material_library_loader.cpp
  profile_table.cpp
  scenario_defaults.cpp
  physical_bounds.cpp
  scenario_validate.cpp
  scenario_loader.cpp
  fnv_hash.cpp
)
target_include_directories(despin_scenario PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_scenario
  PUBLIC despin_scenario_proto protobuf::libprotobuf despin_physics Eigen3::Eigen
  PRIVATE despin_merit_expression despin_warnings)
