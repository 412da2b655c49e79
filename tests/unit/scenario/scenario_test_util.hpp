// Paths and temporary files shared by the scenario tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "scenario/scenario_loader.hpp"

namespace despin::scenario::test {

inline std::string source(const std::string& rel) { return std::string(DESPIN_SOURCE_DIR) + "/" + rel; }
inline std::string data(const std::string& name) { return source("tests/data/scenarios/" + name); }
inline std::string reference_path() { return source("deploy/scenarios/dmsp-5d2-f11.pbtxt"); }
inline std::string materials_path() { return source("deploy/materials.pbtxt"); }
inline std::string tiny_mesh() { return data("tiny_cube.obj"); }

// The reference scenario with its mesh replaced by the tiny cube, so it loads whether or not
// meshes/dmsp-5d2/ exists yet. Nothing else changes.
inline LoadedScenario load_reference(std::vector<Override> extra = {}) {
  extra.insert(extra.begin(), Override{"target.mesh_path", tiny_mesh()});
  return load_scenario(reference_path(), extra);
}

// A private temporary directory removed at scope exit.
class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("despin_scenario_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter()++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::string path() const { return path_.string(); }

 private:
  static int& counter() {
    static int c = 0;
    return c;
  }
  std::filesystem::path path_;
};

// A valid scenario body with absolute paths, for tests that edit the text itself.
inline constexpr const char* kCubeInertiaAndRate =
    "  inertia_B_kgm2 { ixx: 1 iyy: 1 izz: 1 }\n  omega_BN_B_rad_s { z: 0.5 }\n";
inline std::string valid_scenario_text(const std::string& extra_target = kCubeInertiaAndRate,
                                       const std::string& run = "run { pulses: 10 }") {
  return "material_library_path: \"" + materials_path() + "\"\n"
         "target {\n"
         "  name: \"cube\"\n"
         "  mesh_path: \"" + tiny_mesh() + "\"\n"
         "  mass_kg: 10\n" + extra_target +
         "}\n"
         "laser {\n"
         "  wavelength_nm: 1064 pulse_energy_J: 0.42 pulse_length_ns: 8 rep_rate_hz: 50\n"
         "  waist_radius_mm: 1.43 focus_distance_m: 80 aperture_radius_mm: 100\n"
         "  efficiency_total: 0.2\n"
         "}\n" + run + "\n";
}

// The message of the ScenarioError `f` throws; fails the test when nothing is thrown.
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ScenarioError";
  return "";
}

// The message of loading the reference scenario with `ov` (fails the test when it loads).
inline std::string reference_error(std::vector<Override> ov) {
  return error_of([&] { load_reference(std::move(ov)); });
}

}  // namespace despin::scenario::test
