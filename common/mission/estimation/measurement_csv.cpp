#include "mission/estimation/measurement_csv.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace despin::mission {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

const std::vector<std::string> kColumns = {
    "t_s", "arrival_s", "omega_x_rad_s", "omega_y_rad_s", "omega_z_rad_s", "omega_sigma_rad_s",
    "q_w", "q_x", "q_y", "q_z", "attitude_sigma_rad", "spin_period_s", "period_sigma_s"};

}  // namespace

std::vector<TimedMeasurement> read_measurement_csv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open measurement file");
  std::string line;
  int lineno = 0;
  std::map<std::string, size_t> col;
  std::vector<TimedMeasurement> out;
  while (std::getline(f, line)) {
    ++lineno;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto cells = split(line);
    const std::string at = path + ":" + std::to_string(lineno) + ": ";
    if (col.empty()) {
      for (size_t i = 0; i < cells.size(); ++i) {
        if (std::find(kColumns.begin(), kColumns.end(), cells[i]) == kColumns.end())
          throw std::runtime_error(at + "unknown column '" + cells[i] + "'");
        col[cells[i]] = i;
      }
      if (!col.count("t_s")) throw std::runtime_error(at + "the header needs a t_s column");
      continue;
    }
    if (cells.size() > col.size())
      throw std::runtime_error(at + std::to_string(cells.size()) + " cells, header has " +
                               std::to_string(col.size()));
    auto cell = [&](const std::string& name) -> std::string {
      const auto it = col.find(name);
      return it == col.end() || it->second >= cells.size() ? "" : cells[it->second];
    };
    auto num = [&](const std::string& name) {
      const std::string s = cell(name);
      size_t used = 0;
      double v = NAN;
      try {
        v = std::stod(s, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != s.size() || !std::isfinite(v))
        throw std::runtime_error(at + name + " = '" + s + "': not a finite number");
      return v;
    };
    auto group = [&](std::initializer_list<const char*> names) {
      int set = 0;
      for (const char* n : names) set += !cell(n).empty();
      if (set != 0 && set != static_cast<int>(names.size()))
        throw std::runtime_error(at + "incomplete group starting at " + names.begin()[0] +
                                 ": fill all of its cells or none");
      return set != 0;
    };
    TimedMeasurement t;
    RotationMeasurement& m = t.m;
    m.seq = out.size();
    m.source = "csv:" + path;
    m.t_s = num("t_s");
    t.arrival_s = cell("arrival_s").empty() ? m.t_s : num("arrival_s");
    if (t.arrival_s < m.t_s) throw std::runtime_error(at + "arrival_s is before t_s");
    if (group({"omega_x_rad_s", "omega_y_rad_s", "omega_z_rad_s", "omega_sigma_rad_s"})) {
      m.has_omega = true;
      m.omega_BN_B_rad_s = Vec3(num("omega_x_rad_s"), num("omega_y_rad_s"), num("omega_z_rad_s"));
      const double s = num("omega_sigma_rad_s");
      if (!(s > 0.0)) throw std::runtime_error(at + "omega_sigma_rad_s must be > 0");
      m.omega_cov_rad2_s2 = Mat3::Identity() * s * s;
    }
    if (group({"q_w", "q_x", "q_y", "q_z", "attitude_sigma_rad"})) {
      m.has_attitude = true;
      const Quat q(num("q_w"), num("q_x"), num("q_y"), num("q_z"));
      if (std::abs(q.norm() - 1.0) > 1e-6) throw std::runtime_error(at + "quaternion norm is not 1");
      m.q_BN = q.normalized();
      const double s = num("attitude_sigma_rad");
      if (!(s > 0.0)) throw std::runtime_error(at + "attitude_sigma_rad must be > 0");
      m.attitude_cov_rad2 = Mat3::Identity() * s * s;
    }
    if (group({"spin_period_s", "period_sigma_s"})) {
      m.has_period = true;
      m.spin_period_s = num("spin_period_s");
      m.period_sigma_s = num("period_sigma_s");
      if (!(m.spin_period_s > 0.0 && m.period_sigma_s > 0.0))
        throw std::runtime_error(at + "spin_period_s and period_sigma_s must be > 0");
    }
    if (!(m.has_omega || m.has_attitude || m.has_period))
      throw std::runtime_error(at + "no measured group (omega, attitude or spin period)");
    out.push_back(std::move(t));
  }
  if (col.empty()) throw std::runtime_error(path + ": no header line");
  std::stable_sort(out.begin(), out.end(),
                   [](const TimedMeasurement& a, const TimedMeasurement& b) { return a.arrival_s < b.arrival_s; });
  return out;
}

}  // namespace despin::mission
