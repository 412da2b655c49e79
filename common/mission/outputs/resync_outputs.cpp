#include "mission/outputs/resync_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "mission/outputs/mission_outputs.hpp"
#include "plot/line_plot.hpp"

namespace despin::mission {

const char* const kResyncCsvHeader =
    "seq,t_s,omega_true_x,omega_true_y,omega_true_z,omega_twin_x,omega_twin_y,omega_twin_z,"
    "rate_error_rel,attitude_error_rad,coupling_scale,coupling_scale_sigma,omega_sigma_rad_s,measurements";

void write_resync_csv(const std::vector<ResyncRecord>& rows, const std::string& path) {
  std::ostringstream os;
  os << kResyncCsvHeader << "\n";
  char buf[64];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    os << ',' << buf;
  };
  for (const auto& r : rows) {
    os << r.seq;
    num(r.t_s);
    for (int i = 0; i < 3; ++i) num(r.omega_true_B_rad_s[i]);
    for (int i = 0; i < 3; ++i) num(r.omega_twin_B_rad_s[i]);
    num(r.rate_error_rel);
    num(r.attitude_error_rad);
    num(r.coupling_scale);
    num(r.coupling_scale_sigma);
    num(r.omega_sigma_rad_s);
    os << ',' << r.measurements << "\n";
  }
  write_file_atomically(path, os.str());
}

void write_resync_plots(const std::vector<ResyncRecord>& rows, double true_coupling_scale,
                        const std::string& out_dir) {
  plot::LinePlot err;
  err.title = "Twin rate error against the plant's truth";
  err.x_label = "mission time [s]";
  err.y_label = "log10 |w_twin - w_true| / |w_true|";
  plot::Series e{"rate error", {}, {}, 0x1f77b4, false};
  plot::LinePlot k;
  k.title = "Coupling scale estimate k";
  k.x_label = "mission time [s]";
  k.y_label = "k";
  plot::Series kh{"k estimate", {}, {}, 0x1f77b4, false};
  plot::Series lo{"k - 1 sigma", {}, {}, 0x9ecae1, false};
  plot::Series hi{"k + 1 sigma", {}, {}, 0x9ecae1, false};
  plot::Series kt{"true k", {}, {}, 0xd62728, false};
  for (const auto& r : rows) {
    e.x.push_back(r.t_s);
    e.y.push_back(std::log10(std::max(r.rate_error_rel, 1e-16)));
    kh.x.push_back(r.t_s);
    kh.y.push_back(r.coupling_scale);
    lo.x.push_back(r.t_s);
    lo.y.push_back(r.coupling_scale - r.coupling_scale_sigma);
    hi.x.push_back(r.t_s);
    hi.y.push_back(r.coupling_scale + r.coupling_scale_sigma);
    kt.x.push_back(r.t_s);
    kt.y.push_back(true_coupling_scale);
  }
  err.series = {e};
  k.series = {lo, hi, kt, kh};
  plot::write_png(err, out_dir + "/resync_rate_error.png");
  plot::write_png(k, out_dir + "/resync_k.png");
}

nlohmann::json resync_json(const std::vector<ResyncRecord>& rows, const ResyncStats& s) {
  nlohmann::json j;
  j["true_coupling_scale"] = s.true_coupling_scale;
  if (s.counters_known) {
    j["measurements_sampled"] = s.plant.sampled;
    j["measurements_delivered"] = s.plant.delivered;
    j["outliers_injected"] = s.plant.outliers_injected;
    j["file_measurements_delivered"] = s.file_delivered;
    j["accepted"] = s.estimator.accepted;
    j["rejected"] = s.estimator.rejected;
    j["too_old"] = s.estimator.too_old;
    j["late"] = s.estimator.late;
    j["replays"] = s.estimator.replays;
  } else {
    j["counters"] = "not on the wire in distributed runs: see the despin-twin and despin-plant logs";
  }
  if (!rows.empty()) {
    const auto& r = rows.back();
    j["final_t_s"] = r.t_s;
    j["final_rate_error_rel"] = r.rate_error_rel;
    j["final_attitude_error_rad"] = r.attitude_error_rad;
    j["final_coupling_scale"] = r.coupling_scale;
    j["final_coupling_scale_sigma"] = r.coupling_scale_sigma;
  }
  return j;
}

}  // namespace despin::mission
