#include "forecast/response_cache.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "scenario/fnv_hash.hpp"

namespace despin::forecast {
namespace {

constexpr const char* kMagic = "despin-response-grid 1\n";
constexpr int kDoublesPerNode = 11;

bool plain_token(const std::string& s) {
  return !s.empty() && s.find_first_of(" \t\r\n") == std::string::npos;
}

std::string fmt(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

CacheRead fail(CacheStatus st, const std::string& path, const std::string& why) {
  CacheRead r;
  r.status = st;
  r.message = "response cache " + path + ": " + why;
  return r;
}

}  // namespace

void write_response_cache(const std::string& path, const CacheKey& key, const ResponseGrid& grid) {
  if (!plain_token(key.scenario_hash) || !plain_token(key.code_version)) {
    throw std::invalid_argument("response cache: key fields must be non-empty and without whitespace");
  }
  const ResponseGridSpec& s = grid.spec();
  std::vector<double> payload;
  payload.reserve(grid.size() * kDoublesPerNode);
  for (int j = 0; j < s.elevation_nodes; ++j) {
    for (int i = 0; i < s.azimuth_nodes; ++i) {
      const PulseResponse& r = grid.node(i, j);
      for (int a = 0; a < 3; ++a) payload.push_back(r.delta_L_B_kgm2_s[a]);
      for (int a = 0; a < 3; ++a) payload.push_back(r.delta_p_B_Ns[a]);
      payload.insert(payload.end(), {r.energy_on_target_J, r.energy_restricted_J, r.fired, 0.0, 0.0});
    }
  }
  std::string text = kMagic;
  text += "scenario_hash " + key.scenario_hash + "\ncode_version " + key.code_version + "\n";
  text += "grid " + std::to_string(s.azimuth_nodes) + " " + std::to_string(s.elevation_nodes) + " " +
          fmt(s.elevation_min_rad) + " " + fmt(s.elevation_max_rad) + "\n";
  const size_t bytes = payload.size() * sizeof(double);
  text += "payload " + std::to_string(bytes) + "\n";
  text.append(reinterpret_cast<const char*>(payload.data()), bytes);
  text += "\nfnv1a64 " + scenario::fnv1a_64_hex(text) + "\n";

  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!f) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("response cache: cannot write " + tmp);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("response cache: cannot move " + tmp + " to " + path);
  }
}

CacheRead read_response_cache(const std::string& path, const CacheKey& key) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return fail(CacheStatus::kMissing, path, "no such file");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string all = ss.str();

  // Checksum line: "\nfnv1a64 " + 16 hex + "\n" at the very end.
  const std::string tag = "\nfnv1a64 ";
  const size_t tail = tag.size() + 16 + 1;
  if (all.size() < tail || all.compare(all.size() - tail, tag.size(), tag) != 0 || all.back() != '\n') {
    return fail(CacheStatus::kCorrupt, path, "truncated or not a response cache (no checksum line)");
  }
  const std::string body = all.substr(0, all.size() - tail + 1);  // up to and including '\n'
  const std::string stored = all.substr(all.size() - 17, 16);
  if (scenario::fnv1a_64_hex(body.substr(0, body.size() - 1)) != stored) {
    return fail(CacheStatus::kCorrupt, path, "checksum mismatch (damaged file)");
  }
  if (body.rfind(kMagic, 0) != 0) return fail(CacheStatus::kCorrupt, path, "not a version-1 response cache");

  std::istringstream in(body.substr(std::strlen(kMagic)));
  std::string w1, hash, w2, version, w3, w4;
  ResponseGridSpec spec;
  size_t bytes = 0;
  in >> w1 >> hash >> w2 >> version >> w3 >> spec.azimuth_nodes >> spec.elevation_nodes >>
      spec.elevation_min_rad >> spec.elevation_max_rad >> w4 >> bytes;
  if (!in || w1 != "scenario_hash" || w2 != "code_version" || w3 != "grid" || w4 != "payload" ||
      in.get() != '\n') {
    return fail(CacheStatus::kCorrupt, path, "malformed header");
  }
  if (hash != key.scenario_hash || version != key.code_version) {
    return fail(CacheStatus::kStale, path, "built for scenario " + hash + " / code " + version +
                                               ", not " + key.scenario_hash + " / " + key.code_version);
  }
  std::optional<ResponseGrid> grid;
  try {
    grid.emplace(spec);
  } catch (const std::invalid_argument& e) {
    return fail(CacheStatus::kCorrupt, path, std::string("bad grid: ") + e.what());
  }
  const size_t start = std::strlen(kMagic) + static_cast<size_t>(in.tellg());
  if (bytes != grid->size() * kDoublesPerNode * sizeof(double) || start + bytes + 1 != body.size()) {
    return fail(CacheStatus::kCorrupt, path, "payload size does not match the grid");
  }
  std::vector<double> v(bytes / sizeof(double));
  std::memcpy(v.data(), body.data() + start, bytes);
  size_t k = 0;
  for (int j = 0; j < spec.elevation_nodes; ++j) {
    for (int i = 0; i < spec.azimuth_nodes; ++i, k += kDoublesPerNode) {
      PulseResponse& r = grid->node(i, j);
      r.delta_L_B_kgm2_s = Vec3(v[k], v[k + 1], v[k + 2]);
      r.delta_p_B_Ns = Vec3(v[k + 3], v[k + 4], v[k + 5]);
      r.energy_on_target_J = v[k + 6];
      r.energy_restricted_J = v[k + 7];
      r.fired = v[k + 8];
    }
  }
  CacheRead r;
  r.status = CacheStatus::kLoaded;
  r.grid = std::move(grid);
  return r;
}

}  // namespace despin::forecast
