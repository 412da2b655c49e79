# despin_geometry: mesh loading (assimp), mass properties (divergence theorem), Embree scene,
# and the mesh report behind `despin inspect-mesh`.
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(nlohmann_json REQUIRED)

if(TARGET assimp::assimp)
  set(_despin_assimp assimp::assimp)
else()
  set(_despin_assimp ${ASSIMP_LIBRARIES})
endif()

# The mesh loader alone (assimp and its guards), so the mesh fuzz targets link only it.
add_library(despin_mesh_loader STATIC
  target_mesh.cpp
  mesh_loader.cpp
  assimp_import.cpp
  assimp_mesh_source.cpp
  obj_reader.cpp
  mesh_winding.cpp
  ply_header_check.cpp
  gltf_check.cpp
  gltf_source.cpp
)
target_include_directories(despin_mesh_loader PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_mesh_loader
  PUBLIC despin_physics Eigen3::Eigen
  PRIVATE ${_despin_assimp} nlohmann_json::nlohmann_json despin_warnings)

add_library(despin_geometry STATIC
  mass_properties.cpp
  embree_scene.cpp
  mesh_report.cpp
  mesh_writer.cpp
  primitives.cpp
)
target_include_directories(despin_geometry PUBLIC ${DESPIN_SOURCE_DIR}/common)
target_link_libraries(despin_geometry
  PUBLIC despin_mesh_loader despin_physics embree Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE ${_despin_assimp} despin_warnings)
