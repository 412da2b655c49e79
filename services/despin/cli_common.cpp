#include "cli_common.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <new>

#include "mission/cores/target_model.hpp"

namespace despin::cli {

void ScenarioArgs::add_to(CLI::App& cmd) {
  cmd.add_option("SCENARIO", path, "scenario file (.pbtxt)")->required();
  cmd.add_option("--set", sets, "override a scenario field, e.g. --set laser.rep_rate_hz=100 (repeatable)");
}

scenario::LoadedScenario ScenarioArgs::load(const std::vector<scenario::Override>& extra,
                                            const std::vector<scenario::Override>& first) const {
  std::vector<scenario::Override> overrides = first;
  for (const auto& s : sets) overrides.push_back(scenario::parse_override(s));
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return scenario::load_scenario(path, overrides);
}

void require_laser_outside_target(const scenario::LoadedScenario& scn, const mission::TargetModel& model) {
  const double r = model.scene().bounding_radius_m();
  const double d = scn.laser_position_N_m.norm();
  // The merit maps view the target over asin(r / d) · 1.05 and need that below 90°.
  if (d > r && std::asin(r / d) * 1.05 < M_PI / 2) return;
  char msg[320];
  std::snprintf(msg, sizeof msg,
                "%s: geometry.laser_position_N_m: distance %.6g m is %s the target's bounding sphere "
                "(radius %.6g m about the centre of mass, mesh %s); the laser must see the target "
                "from outside (distance > %.6g m)",
                scn.source_path.c_str(), d, d > r ? "too close to" : "inside", r,
                scn.proto.target().mesh_path().c_str(), r / std::sin(M_PI / 2 / 1.05));
  throw std::invalid_argument(msg);
}

int guarded(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    // Never "std::bad_alloc": say what happened and that the input is the likely cause.
    std::cerr << "despin " << command
              << ": out of memory (an input claims more data than this machine can hold; it is "
                 "probably corrupt)" << std::endl;
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "despin " << command << ": " << e.what() << std::endl;
    return 1;
  }
}

std::string format_vec(const Vec3& v, const char* fmt) {
  char a[40], b[40], c[40];
  std::snprintf(a, sizeof a, fmt, v.x());
  std::snprintf(b, sizeof b, fmt, v.y());
  std::snprintf(c, sizeof c, fmt, v.z());
  return std::string("(") + a + ", " + b + ", " + c + ")";
}

}  // namespace despin::cli
