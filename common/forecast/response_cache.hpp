// On-disk cache of a ResponseGrid (docs/forecast.md): built once per scenario and code
// version, reused across runs. A file for another scenario or code version is stale and never
// used; a damaged file is reported and treated as missing, so the caller rebuilds.
//
// Format (version 1, machine-local: doubles in the host's byte order):
//   "despin-response-grid 1\n"
//   "scenario_hash <text>\n" "code_version <text>\n"
//   "grid <n_az> <n_el> <el_min %.17g> <el_max %.17g>\n"
//   "payload <bytes>\n" then n_az·n_el nodes of 11 doubles (ΔL_B xyz, Δp_B xyz, energy on
//   target, energy restricted, fired, 2 reserved zeros), then
//   "\nfnv1a64 <16 hex digits of everything before this line>\n".
// Writes go to a temporary file renamed into place: a reader never sees half a file.
#pragma once

#include <optional>
#include <string>

#include "forecast/response_grid.hpp"

namespace despin::forecast {

struct CacheKey {
  std::string scenario_hash;  // e.g. LoadedScenario::hash (FNV-1a 64 of the resolved text)
  std::string code_version;   // whatever identifies the builder's code; no spaces or newlines
};

enum class CacheStatus { kLoaded, kMissing, kStale, kCorrupt };

struct CacheRead {
  CacheStatus status = CacheStatus::kMissing;
  std::string message;              // why not loaded: names the file and the reason
  std::optional<ResponseGrid> grid;  // set when kLoaded
};

CacheRead read_response_cache(const std::string& path, const CacheKey& key);

// Throws std::runtime_error naming the file when it cannot be written, and
// std::invalid_argument for a key with whitespace.
void write_response_cache(const std::string& path, const CacheKey& key, const ResponseGrid& grid);

}  // namespace despin::forecast
