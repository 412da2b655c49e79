# despin_wire: the cores' plain structs <-> the IDL samples (idl/despin.idl, Fast DDS types).
# No DDS entities: only the generated types, so `despin report` decodes recordings with it.
add_library(despin_wire STATIC wire_convert.cpp measurement_wire.cpp plant_truth_wire.cpp
  sample_checks.cpp rejections.cpp)
target_include_directories(despin_wire PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_wire PUBLIC despin_idl_fastdds despin_mission_cores PRIVATE despin_warnings)
# despin_recorded_samples: the pulse-cycle samples of an MCAP recording, decoded (despin report,
# and the supervisor's recovery of what it missed).
add_library(despin_recorded_samples STATIC recorded_samples.cpp)
target_link_libraries(despin_recorded_samples PUBLIC despin_wire despin_mcap PRIVATE despin_warnings)
