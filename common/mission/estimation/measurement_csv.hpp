// A file of measured rotation states (docs/resync.md): real measurements, e.g. a light-curve spin
// period, fed to the twin's estimator (scenario resync.measurement_csv_path in the in-process
// closed loop, `despin-plant --feed FILE` over DDS).
//
// CSV, one measurement per row, '#' starts a comment line. The header names the columns, in
// any order; only t_s is required. A group is present when all of its cells are non-empty:
//   t_s                                   mission time the measurement refers to [s]
//   arrival_s                             when it becomes available (≥ t_s), default t_s
//   omega_x_rad_s, omega_y_rad_s, omega_z_rad_s, omega_sigma_rad_s     ω in B, 1σ per axis
//   q_w, q_x, q_y, q_z, attitude_sigma_rad                             q_BN, 1σ per axis (B)
//   spin_period_s, period_sigma_s                                      2π/|ω|, 1σ
#pragma once

#include <string>
#include <vector>

#include "mission/cores/rotation_measurement.hpp"

namespace despin::mission {

struct TimedMeasurement {
  double arrival_s = 0.0;
  RotationMeasurement m;
};

// Sorted by arrival (stable). Throws std::runtime_error "file:line: problem" on any bad cell,
// an unknown column, a row without any measured group, or arrival before t_s.
std::vector<TimedMeasurement> read_measurement_csv(const std::string& path);

}  // namespace despin::mission
