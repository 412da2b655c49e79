#include "mission/cores/mission_forecaster.hpp"

#include <cmath>
#include <stdexcept>

namespace despin::mission {

MissionForecaster::MissionForecaster(ForecastConfig cfg) : cfg_(cfg) {
  if (!(cfg_.rep_rate_hz > 0.0)) throw std::invalid_argument("MissionForecaster: rep_rate_hz must be > 0");
  if (!(cfg_.capture_rate_rad_s >= 0.0)) throw std::invalid_argument("MissionForecaster: capture rate must be >= 0");
}

void MissionForecaster::add_pulse(const TwinState& before, const Vec3& dL_N, double energy_J) {
  pulses_.push_back({before.t_s, dL_N, energy_J});
  const double rate = before.omega_BN_B_rad_s.norm();
  const double keep = rate > 0.0 ? 2.0 * std::ceil(2.0 * M_PI / rate * cfg_.rep_rate_hz) : 1.0;
  while (static_cast<double>(pulses_.size()) > keep) pulses_.pop_front();
}

MissionForecastFigures MissionForecaster::forecast(const TwinState& s, double k, double sigma_k) const {
  MissionForecastFigures f;
  f.seq = s.seq;
  f.t_s = s.t_s;
  f.coupling_scale = k;
  f.coupling_scale_sigma = sigma_k;
  const double rate = s.omega_BN_B_rad_s.norm();
  f.L_kgm2_s = s.L_N_kgm2_s.norm();
  f.capture_L_kgm2_s = rate > 0.0 ? f.L_kgm2_s * std::min(1.0, cfg_.capture_rate_rad_s / rate) : 0.0;
  f.captured = rate <= cfg_.capture_rate_rad_s;
  if (f.captured) {
    f.valid = true;
    f.capture_time_s = s.t_s;
    return f;
  }
  const double period_s = 2.0 * M_PI / rate;
  const double dt = 1.0 / cfg_.rep_rate_hz;
  const auto n_rev = static_cast<size_t>(std::llround(period_s / dt));
  if (n_rev == 0 || pulses_.size() < n_rev || !(f.L_kgm2_s > 0.0)) return f;
  const Vec3 axis = s.L_N_kgm2_s / f.L_kgm2_s;
  // The last revolution (n_rev pulses) and, when held, the one before it.
  auto sums = [&](size_t first, size_t n, double& energy) {
    double axial = 0.0;
    energy = 0.0;
    for (size_t i = first; i < first + n; ++i) {
      axial += pulses_[i].dL_N.dot(axis);
      energy += pulses_[i].energy_J;
    }
    return axial / (n * dt);
  };
  double energy = 0.0, energy_prev = 0.0;
  const double r_nominal = sums(pulses_.size() - n_rev, n_rev, energy);
  if (pulses_.size() >= 2 * n_rev && r_nominal != 0.0) {
    const double r_prev = sums(pulses_.size() - 2 * n_rev, n_rev, energy_prev);
    f.model_error = std::abs(r_nominal - r_prev) / std::abs(r_nominal);
  }
  f.despin_rate_kgm2_s2 = k * r_nominal;
  if (!(f.despin_rate_kgm2_s2 < 0.0) || !(k > 0.0)) return f;  // not de-spinning: no capture ahead
  f.valid = true;
  f.time_to_capture_s = (f.L_kgm2_s - f.capture_L_kgm2_s) / -f.despin_rate_kgm2_s2;
  f.capture_time_s = s.t_s + f.time_to_capture_s;
  f.capture_time_sigma_s = f.time_to_capture_s * sigma_k / k;
  f.energy_to_capture_J = energy / (n_rev * dt) * f.time_to_capture_s;
  return f;
}

}  // namespace despin::mission
