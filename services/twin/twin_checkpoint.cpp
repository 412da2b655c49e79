// The twin's checkpoint file (see twin_checkpoint.hpp).
#include "twin_checkpoint.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace despin::services {

namespace {

constexpr const char* kMagic = "despin-twin-checkpoint 1";

std::string hex(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

}  // namespace

void write_twin_checkpoint(const std::string& path, const TwinCheckpoint& c) {
  std::ostringstream s;
  s << kMagic << "\n"
    << "target_id " << c.target_id << "\n"
    << "scenario_hash " << c.scenario_hash << "\n"
    << "seq " << c.seq << "\n"
    << "pulses_applied " << c.pulses_applied << "\n"
    << "q_BN " << hex(c.q_BN.w()) << ' ' << hex(c.q_BN.x()) << ' ' << hex(c.q_BN.y()) << ' '
    << hex(c.q_BN.z()) << "\n"
    << "omega_BN_B_rad_s " << hex(c.omega_BN_B_rad_s.x()) << ' ' << hex(c.omega_BN_B_rad_s.y()) << ' '
    << hex(c.omega_BN_B_rad_s.z()) << "\n";
  const std::string text = s.str(), tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  const bool ok = f != nullptr && std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int err = errno;
  if (f != nullptr && std::fclose(f) != 0 && ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write the twin checkpoint: " + std::strerror(errno));
  }
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = ok ? errno : err;
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write the twin checkpoint: " + std::strerror(e));
  }
}

std::optional<TwinCheckpoint> read_twin_checkpoint(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  TwinCheckpoint c;
  std::string line;
  int n = 0;
  auto bad = [&](const std::string& what) {
    return std::runtime_error(path + ": line " + std::to_string(n) + ": " + what +
                              " (not a despin-twin checkpoint, or cut short)");
  };
  auto number = [&](std::istringstream& s) {
    std::string w;
    s >> w;
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (w.empty() || *end != '\0') throw bad("'" + w + "' is not a number");
    return v;
  };
  bool have[7] = {};
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      if (line != kMagic) throw bad("expected '" + std::string(kMagic) + "'");
      have[0] = true;
      continue;
    }
    std::istringstream s(line);
    std::string key;
    s >> key;
    if (key == "target_id") { s >> c.target_id; have[1] = true; }
    else if (key == "scenario_hash") { s >> c.scenario_hash; have[2] = true; }
    else if (key == "seq") { if (!(s >> c.seq)) throw bad("seq"); have[3] = true; }
    else if (key == "pulses_applied") { if (!(s >> c.pulses_applied)) throw bad("pulses_applied"); have[4] = true; }
    else if (key == "q_BN") {
      const double w = number(s), x = number(s), y = number(s), z = number(s);
      c.q_BN = Quat(w, x, y, z);
      have[5] = true;
    } else if (key == "omega_BN_B_rad_s") {
      const double x = number(s), y = number(s), z = number(s);
      c.omega_BN_B_rad_s = Vec3(x, y, z);
      have[6] = true;
    } else {
      throw bad("unknown key '" + key + "'");
    }
  }
  for (bool h : have)
    if (!h) throw bad("missing a field");
  return c;
}

}  // namespace despin::services
