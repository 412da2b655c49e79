#include "mission/outputs/mission_outputs.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "plot/line_plot.hpp"

namespace despin::mission {

const char* const kPulsesCsvHeader =
    "seq,t_s,held,omega_B_x_rad_s,omega_B_y_rad_s,omega_B_z_rad_s,"
    "L_N_x_kgm2_s,L_N_y_kgm2_s,L_N_z_kgm2_s,"
    "dL_N_x_kgm2_s,dL_N_y_kgm2_s,dL_N_z_kgm2_s,"
    "dL_B_x_kgm2_s,dL_B_y_kgm2_s,dL_B_z_kgm2_s,"
    "energy_fired_J,energy_on_target_J,energy_restricted_J,energy_missed_J,energy_clipped_J,"
    "hits,peak_fluence_J_cm2,mean_cm_Ns_J,"
    "aim_dir_N_x,aim_dir_N_y,aim_dir_N_z,aim_point_B_x_m,aim_point_B_y_m,aim_point_B_z_m";

namespace {

void put(std::ostringstream& os, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, ",%.17g", v);
  os << buf;
}
void put3(std::ostringstream& os, const Vec3& v) { put(os, v.x()); put(os, v.y()); put(os, v.z()); }

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".partial";
  // On every failure the .partial file goes too: nothing half-written stays behind.
  auto fail = [&](const std::string& why) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot write " + path + why);
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(": a directory is in the way");
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) fail("");
    f << text;
    f.flush();
    if (!f) fail(" (disk full?)");
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) fail(": " + ec.message());
}

std::string pulses_csv_row(const PulseRecord& r) {
  std::ostringstream os;
  os << r.seq;
  put(os, r.t_s);
  os << ',' << (r.held ? 1 : 0);
  put3(os, r.omega_BN_B_rad_s);
  put3(os, r.L_N_kgm2_s);
  put3(os, r.delta_L_N_kgm2_s);
  put3(os, r.delta_L_B_kgm2_s);
  put(os, r.energy_fired_J);
  put(os, r.energy_on_target_J);
  put(os, r.energy_restricted_J);
  put(os, r.energy_missed_J);
  put(os, r.energy_clipped_J);
  os << ',' << r.hits;
  put(os, r.peak_fluence_J_cm2);
  put(os, r.mean_cm_Ns_J);
  put3(os, r.aim_dir_N);
  put3(os, r.aim_point_B_m);
  os << '\n';
  return os.str();
}

void write_pulses_csv(const std::vector<PulseRecord>& records, const std::string& path) {
  std::string text = std::string(kPulsesCsvHeader) + '\n';
  for (const auto& r : records) text += pulses_csv_row(r);
  write_file_atomically(path, text);
}

std::vector<PulseRecord> read_pulses_csv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open");
  std::string line;
  std::getline(f, line);
  if (line != kPulsesCsvHeader) throw std::runtime_error(path + ":1: not a despin pulses.csv header");
  std::vector<PulseRecord> out;
  int lineno = 1;
  while (std::getline(f, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      try {
        v.push_back(std::stod(cell));
      } catch (const std::exception&) {
        throw std::runtime_error(path + ":" + std::to_string(lineno) + ": bad number '" + cell + "'");
      }
    }
    if (v.size() != 29) {
      throw std::runtime_error(path + ":" + std::to_string(lineno) + ": expected 29 columns, got " +
                               std::to_string(v.size()));
    }
    PulseRecord r;
    size_t i = 0;
    auto vec = [&]() { Vec3 x(v[i], v[i + 1], v[i + 2]); i += 3; return x; };
    r.seq = static_cast<uint64_t>(v[i++]);
    r.t_s = v[i++];
    r.held = v[i++] != 0.0;
    r.omega_BN_B_rad_s = vec();
    r.L_N_kgm2_s = vec();
    r.delta_L_N_kgm2_s = vec();
    r.delta_L_B_kgm2_s = vec();
    r.energy_fired_J = v[i++];
    r.energy_on_target_J = v[i++];
    r.energy_restricted_J = v[i++];
    r.energy_missed_J = v[i++];
    r.energy_clipped_J = v[i++];
    r.hits = static_cast<int>(v[i++]);
    r.peak_fluence_J_cm2 = v[i++];
    r.mean_cm_Ns_J = v[i++];
    r.aim_dir_N = vec();
    r.aim_point_B_m = vec();
    out.push_back(r);
  }
  return out;
}

void write_summary_json(const nlohmann::json& summary, const std::string& path) {
  write_file_atomically(path, summary.dump(2) + "\n");
}

void write_mission_plots(const std::vector<PulseRecord>& records, const std::string& out_dir) {
  plot::LinePlot omega{"Change of angular velocity since the start (body frame)", "time [s]",
                       "omega - omega_0 [mdeg/s]", {}, 1000, 600};
  plot::LinePlot dL{"Angular impulse per pulse (body frame)", "time [s]", "dL [g m^2/s]", {}, 1000, 600};
  const unsigned colours[3] = {0xd62728, 0x2ca02c, 0x1f77b4};
  const char* axes[3] = {"x", "y", "z"};
  // Long runs: thin to at most ~4000 points per series (every n-th pulse, exact values).
  const size_t stride = std::max<size_t>(1, records.size() / 4000);
  for (int a = 0; a < 3; ++a) {
    plot::Series so{std::string("omega_") + axes[a], {}, {}, colours[a], false};
    plot::Series sd{std::string("dL_") + axes[a], {}, {}, colours[a], false};
    for (size_t i = 0; i < records.size(); i += stride) {
      const auto& r = records[i];
      so.x.push_back(r.t_s);
      so.y.push_back((r.omega_BN_B_rad_s[a] - records.front().omega_BN_B_rad_s[a]) * 180.0 / M_PI * 1e3);
      sd.x.push_back(r.t_s);
      sd.y.push_back(r.delta_L_B_kgm2_s[a] * 1e3);
    }
    omega.series.push_back(std::move(so));
    dL.series.push_back(std::move(sd));
  }
  plot::write_png(omega, out_dir + "/omega.png");
  plot::write_png(dL, out_dir + "/delta_L.png");
}

}  // namespace despin::mission
