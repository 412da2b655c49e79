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
