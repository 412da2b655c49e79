// The one-line JSON counters a child process (the recorder, the console) writes as it exits,
// read back into the run's summary: the parsed object, or the raw line when it is not JSON,
// or nothing when the file is absent.
#pragma once

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace despin::services {

inline void add_counters_from(nlohmann::json& r, const std::string& path) {
  std::ifstream f(path);
  std::string line;
  if (!std::getline(f, line)) return;
  try {
    r["counters"] = nlohmann::json::parse(line);
  } catch (const std::exception&) {
    r["counters"] = line;
  }
}

}  // namespace despin::services
