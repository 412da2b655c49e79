#include "mission/cores/jitter_core.hpp"

#include <cmath>
#include <stdexcept>

namespace despin::mission {

namespace {
// Fixed stream ids: the value of each disturbance depends on (seed, stream, step) only.
constexpr uint64_t kStreamAngle1 = 1, kStreamAngle2 = 2;
constexpr uint64_t kStreamServicer = 10, kStreamTarget = 20;  // + axis 0..2
}  // namespace

JitterCore::JitterCore(JitterConfig cfg) : cfg_(std::move(cfg)) {
  if (!(cfg_.rep_rate_hz > 0.0)) throw std::invalid_argument("jitter: rep_rate_hz must be > 0");
  reset();
}

void JitterCore::reset() {
  processes_[0] = std::make_unique<physics::OuProcess>(cfg_.angle_1, cfg_.seed, kStreamAngle1);
  processes_[1] = std::make_unique<physics::OuProcess>(cfg_.angle_2, cfg_.seed, kStreamAngle2);
  for (uint64_t a = 0; a < 3; ++a) {
    processes_[2 + a] = std::make_unique<physics::OuProcess>(cfg_.servicer_position, cfg_.seed,
                                                              kStreamServicer + a);
    processes_[5 + a] = std::make_unique<physics::OuProcess>(cfg_.target_position, cfg_.seed,
                                                              kStreamTarget + a);
  }
}

trace::Disturbance JitterCore::at(uint64_t seq) {
  const double t_s = static_cast<double>(seq) / cfg_.rep_rate_hz;
  trace::Disturbance d;
  d.jitter_angle_1_rad = processes_[0]->value_at_time(t_s);
  d.jitter_angle_2_rad = processes_[1]->value_at_time(t_s);
  for (int a = 0; a < 3; ++a) {
    d.servicer_offset_N_m[a] = processes_[2 + a]->value_at_time(t_s);
    d.target_offset_N_m[a] = processes_[5 + a]->value_at_time(t_s);
  }
  return d;
}

double JitterCore::pointing_rms_rad(double range_m) const {
  const double s1 = cfg_.angle_1.sigma, s2 = cfg_.angle_2.sigma;
  const double beam2 = 0.5 * (s1 * s1 + s2 * s2);
  const double sp = cfg_.servicer_position.sigma, st = cfg_.target_position.sigma;
  const double pos2 = (sp * sp + st * st) / (range_m * range_m);
  return std::sqrt(beam2 + pos2);
}

}  // namespace despin::mission
