# despin_physics: units, beam caustic and ray bundle, coupling models, materials,
# rigid body, OU jitter and the laser budget (docs/physics.md).
add_library(despin_physics STATIC
  beam.cpp
  beam_sampling.cpp
  coupling.cpp
  laser_budget.cpp
  material.cpp
  ou_process.cpp
  rigid_body.cpp
)
target_include_directories(despin_physics PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_physics PUBLIC Eigen3::Eigen PRIVATE despin_warnings)
