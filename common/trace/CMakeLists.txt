# despin_trace: the ablation tracer core (beam -> rays -> Embree -> impulses), docs/physics.md.
find_package(embree 3 REQUIRED)
add_library(despin_trace STATIC
  ablation_tracer.cpp
  beam_pose.cpp
  ray_query.cpp
)
target_include_directories(despin_trace PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_trace
  PUBLIC despin_geometry despin_physics embree Eigen3::Eigen
  PRIVATE TBB::tbb despin_warnings)
