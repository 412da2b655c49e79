#include "foxglove/scene_mesh.hpp"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "mission/cores/target_model.hpp"
#include "scenario/scenario_loader.hpp"

namespace despin::foxglove {

SceneMesh scene_mesh_from_scenario_text(const std::string& text) {
  // The scenario loader reads files (relative includes resolve against its folder; the
  // announced text has absolute paths): a private file for the time of the load.
  static std::atomic<int> counter{0};
  const auto path = std::filesystem::temp_directory_path() /
                    ("despin-scene-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + ".pbtxt");
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + path.string());
  }
  std::optional<scenario::LoadedScenario> scn;
  try {
    scn = scenario::load_scenario(path.string());
  } catch (const std::exception& e) {
    std::filesystem::remove(path);
    throw std::runtime_error(std::string("announced scenario: ") + e.what());
  }
  std::filesystem::remove(path);
  const mission::TargetModel model(*scn);
  const auto& mesh = model.mesh();
  SceneMesh s;
  s.vertices_B_m.reserve(mesh.vertices_m.size());
  for (const auto& v : mesh.vertices_m) s.vertices_B_m.push_back({v.x(), v.y(), v.z()});
  for (const auto& t : mesh.triangles) s.triangles.push_back({t.x(), t.y(), t.z()});
  s.face_material = mesh.face_material;
  s.material_names = mesh.material_names;
  s.laser_position_N_m = {scn->laser_position_N_m.x(), scn->laser_position_N_m.y(), scn->laser_position_N_m.z()};
  s.bounding_radius_m = model.scene().bounding_radius_m();
  return s;
}

}  // namespace despin::foxglove
