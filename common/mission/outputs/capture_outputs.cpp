#include "mission/outputs/capture_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "mission/outputs/mission_outputs.hpp"
#include "plot/line_plot.hpp"

namespace despin::mission {
namespace {

constexpr double kDay_s = 86400.0;
nlohmann::json vec_json(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

double capture_L(const SummaryInputs& in) {
  const double w0 = in.initial_omega_BN_B_rad_s.norm();
  return w0 > 0.0 ? in.initial_L_N_kgm2_s.norm() * in.capture_rate_rad_s / w0 : 0.0;
}

}  // namespace

StreamingPulsesCsv::StreamingPulsesCsv(std::string path) : path_(std::move(path)), partial_(path_ + ".partial") {
  f_ = std::fopen(partial_.c_str(), "wb");
  if (f_ == nullptr) throw std::runtime_error("cannot write " + partial_);
  std::setvbuf(f_, nullptr, _IOFBF, 1 << 20);
  std::fprintf(f_, "%s\n", kPulsesCsvHeader);
}

StreamingPulsesCsv::~StreamingPulsesCsv() {
  if (f_ == nullptr) return;
  std::fclose(f_);
  std::error_code ec;
  std::filesystem::remove(partial_, ec);
}

void StreamingPulsesCsv::add(const PulseRecord& r) {
  const std::string row = pulses_csv_row(r);
  if (std::fwrite(row.data(), 1, row.size(), f_) != row.size()) throw std::runtime_error("cannot write " + partial_ + " (disk full?)");
  ++rows_;
}

void StreamingPulsesCsv::finish() {
  const bool ok = std::fflush(f_) == 0;
  std::fclose(f_);
  f_ = nullptr;
  std::error_code ec;
  if (ok) std::filesystem::rename(partial_, path_, ec);
  if (!ok || ec) {
    std::filesystem::remove(partial_, ec);
    throw std::runtime_error("cannot write " + path_);
  }
}

double extrapolated_despin_days(const CaptureResult& r) {
  const Vec3 L0 = r.summary_inputs.initial_L_N_kgm2_s;
  if (L0.norm() == 0.0 || r.first_revolution_s <= 0.0) return -1.0;
  const double dL_axis = r.first_revolution_delta_L_N_kgm2_s.dot(L0.normalized());
  if (!(dL_axis < 0.0)) return -1.0;
  return (L0.norm() - capture_L(r.summary_inputs)) / (-dL_axis / r.first_revolution_s) / kDay_s;
}

nlohmann::json capture_summary_json(const CaptureResult& r) {
  const SummaryInputs& in = r.summary_inputs;
  nlohmann::json j;
  j["complete"] = r.complete;
  j["stop_reason"] = r.stop_reason;
  if (!r.stop_detail.empty()) j["stop_detail"] = r.stop_detail;  // a stop inside a pulse (a cell build)
  j["captured"] = r.captured;
  j["despin_time_days"] = r.captured ? nlohmann::json(r.sim_time_s / kDay_s) : nlohmann::json(nullptr);
  const double est = extrapolated_despin_days(r);
  j["despin_time_estimate_days"] = est >= 0.0 ? nlohmann::json(est) : nlohmann::json(nullptr);
  j["sim_time_s"] = r.sim_time_s;
  j["sim_time_days"] = r.sim_time_s / kDay_s;
  j["pulses"] = r.pulses;
  j["pulses_fired"] = r.pulses_fired;
  j["pulses_held"] = r.pulses_held;
  j["revolutions"] = r.revolutions;
  j["energy_fired_J"] = r.energy_fired_J;
  j["energy_on_target_J"] = r.energy_on_target_J;
  j["energy_restricted_J"] = r.energy_restricted_J;
  j["energy_missed_J"] = r.energy_missed_J;
  j["energy_clipped_J"] = r.energy_clipped_J;
  j["first_revolution_energy_on_target_J"] = r.first_revolution_energy_on_target_J;
  j["delta_L_N_kgm2_s"] = vec_json(r.delta_L_N_kgm2_s);
  const double t = r.sim_time_s;
  j["mean_power_W"] = t > 0.0 ? r.energy_on_target_J / (in.efficiency_total * t) : 0.0;
  j["mean_power_fired_W"] = t > 0.0 ? r.energy_fired_J / (in.efficiency_total * t) : 0.0;
  j["initial_L_kgm2_s"] = in.initial_L_N_kgm2_s.norm();
  j["capture_L_kgm2_s"] = capture_L(in);
  j["final_L_kgm2_s"] = in.final_L_N_kgm2_s.norm();
  j["initial_rate_deg_s"] = in.initial_omega_BN_B_rad_s.norm() * 180.0 / M_PI;
  j["capture_rate_deg_s"] = in.capture_rate_rad_s * 180.0 / M_PI;
  j["final_rate_deg_s"] = in.final_omega_BN_B_rad_s.norm() * 180.0 / M_PI;
  j["omega_final_B_rad_s"] = vec_json(in.final_omega_BN_B_rad_s);
  j["max_transverse_rate_deg_s"] = r.max_transverse_rate_deg_s;
  // The closest the run came to capture (revolution starts and the end): a target that spins up
  // again (docs/targets.md, the axisymmetric ones) shows how far it got.
  if (!r.curve.empty()) {
    const auto lowest = std::min_element(r.curve.begin(), r.curve.end(),
                                         [](const CurvePoint& a, const CurvePoint& b) { return a.rate_deg_s < b.rate_deg_s; });
    j["min_rate_deg_s"] = lowest->rate_deg_s;
    j["min_rate_day"] = lowest->t_s / kDay_s;
  }
  return j;
}

nlohmann::json forecast_error_json(const std::vector<ExactWindow>& windows) {
  nlohmann::json j;
  j["windows"] = nlohmann::json::array();
  double max_axial = 0.0, max_trans = 0.0, max_spread = 0.0, sum_axial = 0.0;
  Vec3 max_component = Vec3::Zero(), max_sem = Vec3::Zero();
  for (const ExactWindow& w : windows) {
    j["windows"].push_back({{"start_seq", w.start_seq}, {"start_t_days", w.start_t_s / kDay_s},
                            {"rate_deg_s", w.rate_deg_s},
                            {"start_q_BN", nlohmann::json::array({w.start_q_BN.w(), w.start_q_BN.x(), w.start_q_BN.y(), w.start_q_BN.z()})},
                            {"start_omega_BN_B_rad_s", vec_json(w.start_omega_BN_B_rad_s)},
                            {"nutation_deg", w.nutation_deg}, {"view_elevation_deg", w.view_elevation_deg},
                            {"roll_deg", w.roll_deg}, {"sweep_deg", w.sweep_deg},
                            {"model_lattice", w.model_lattice}, {"phases", w.phases},
                            {"pulses_per_phase", w.pulses_per_phase}, {"revolutions", w.revolutions},
                            {"axis_N", vec_json(w.axis_N)},
                            {"exact_dL_per_rev_N_kgm2_s", vec_json(w.exact_dL_per_rev_N_kgm2_s)},
                            {"model_dL_per_rev_N_kgm2_s", vec_json(w.model_dL_per_rev_N_kgm2_s)},
                            {"exact_axial_dL_per_rev_kgm2_s", w.exact_axial_per_rev_kgm2_s},
                            {"model_axial_dL_per_rev_kgm2_s", w.model_axial_per_rev_kgm2_s},
                            {"axial_error", w.axial_error}, {"transverse_error", w.transverse_error},
                            {"component_error_N", vec_json(w.component_error_N)},
                            {"exact_phase_spread", w.phase_spread},
                            {"exact_phase_sem_N", vec_json(w.exact_phase_sem_N)},
                            {"exact_energy_on_target_per_rev_J", w.exact_energy_on_target_per_rev_J},
                            {"model_energy_on_target_per_rev_J", w.model_energy_on_target_per_rev_J},
                            {"wall_s", w.wall_s}});
    max_axial = std::max(max_axial, std::abs(w.axial_error));
    max_trans = std::max(max_trans, w.transverse_error);
    max_component = max_component.cwiseMax(w.component_error_N.cwiseAbs());
    max_sem = max_sem.cwiseMax(w.exact_phase_sem_N);
    max_spread = std::max(max_spread, w.phase_spread);
    sum_axial += w.axial_error;
  }
  j["count"] = windows.size();
  j["max_abs_axial_error"] = max_axial;
  j["mean_axial_error"] = windows.empty() ? 0.0 : sum_axial / windows.size();
  j["max_transverse_error"] = max_trans;
  // Per component of N, the largest |model − exact| / |exact ΔL| over the windows, and the
  // largest uncertainty of an exact mean (docs/forecast.md, "The error").
  j["max_abs_component_error_N"] = vec_json(max_component);
  j["max_abs_component_error"] = max_component.maxCoeff();
  j["max_exact_phase_sem_N"] = vec_json(max_sem);
  j["max_exact_phase_spread"] = max_spread;
  return j;
}

void write_despin_curve_plot(const CaptureResult& r, const std::vector<ExactWindow>& windows,
                             const std::string& path) {
  double worst = 0.0;  // the largest component error of ΔL per revolution
  for (const auto& w : windows) worst = std::max(worst, w.component_error_N.cwiseAbs().maxCoeff());
  char title[200];
  if (windows.empty()) {
    std::snprintf(title, sizeof title, "De-spin curve (%s)", r.stop_reason.c_str());
  } else {
    std::snprintf(title, sizeof title, "De-spin curve (%s); model error on %zu exact windows: max per component %.2f %% of |dL|",
                  r.stop_reason.c_str(), windows.size(), 100.0 * worst);
  }
  plot::LinePlot p{title, "time [days]", "rate [deg/s]", {}, 1000, 600};
  plot::Series rate{"|omega|", {}, {}, 0x1f77b4, false};
  plot::Series trans{"transverse rate", {}, {}, 0xd62728, false};
  const size_t stride = std::max<size_t>(1, r.curve.size() / 4000);
  for (size_t i = 0; i < r.curve.size(); i += stride) {
    const CurvePoint& c = r.curve[i];
    rate.x.push_back(c.t_s / kDay_s);
    rate.y.push_back(c.rate_deg_s);
    trans.x.push_back(c.t_s / kDay_s);
    trans.y.push_back(c.transverse_deg_s);
  }
  if (!r.curve.empty() && (r.curve.size() - 1) % stride != 0) {
    rate.x.push_back(r.curve.back().t_s / kDay_s);
    rate.y.push_back(r.curve.back().rate_deg_s);
    trans.x.push_back(r.curve.back().t_s / kDay_s);
    trans.y.push_back(r.curve.back().transverse_deg_s);
  }
  p.series.push_back(std::move(rate));
  p.series.push_back(std::move(trans));
  const double est = extrapolated_despin_days(r);
  const double w0 = r.summary_inputs.initial_omega_BN_B_rad_s.norm() * 180.0 / M_PI;
  const double wc = r.summary_inputs.capture_rate_rad_s * 180.0 / M_PI;
  if (est > 0.0) {  // |ω| ∝ |L| for a spin about a principal axis, |L| linear in time
    p.series.push_back({"extrapolated from revolution 1", {0.0, est}, {w0, wc}, 0x7f7f7f, false});
  }
  if (!windows.empty()) {
    plot::Series marks{"exact windows", {}, {}, 0x2ca02c, true};
    for (const auto& w : windows) {
      marks.x.push_back(w.start_t_s / kDay_s);
      marks.y.push_back(w.rate_deg_s);
    }
    p.series.push_back(std::move(marks));
  }
  plot::write_png(p, path);
}

}  // namespace despin::mission
