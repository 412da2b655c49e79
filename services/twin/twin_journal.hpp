// despin-twin's journal in a closed-loop lockstep run (docs/faults.md, kit/state_journal.hpp):
// what the estimator was given, in order, so that a twin killed mid-run and started again
// with the same --checkpoint file replays it through the same estimator and continues
// bit-identically (its state, covariance and measurement history are the dead twin's).
//   M <measurement: seq t_s flags numbers..., hexadecimal> <source>   a measurement of the next batch
//   S <seq>                                                           TwinState seq published after that batch
//   R <seq> <f|h|n> <dL_N x y z> <energy fired>                      PulseResult seq applied (fired, held, none)
// Each S and R (with its batch) is one append, written before the state is published or the
// pulse applied.
#pragma once

#include <cstdint>
#include <string>

#include "mission/cores/rotation_measurement.hpp"
#include "physics/units.hpp"

namespace despin::services {

std::string measurement_line(const mission::RotationMeasurement& m);
// Throws std::runtime_error "journal line N: ..." when the line is not an M entry.
mission::RotationMeasurement measurement_from_line(const std::string& line, size_t n);

struct AppliedPulse {
  uint64_t seq = 0;
  char kind = 'n';  // 'f' fired, 'h' held, 'n' none arrived (a real-time miss)
  Vec3 delta_L_N_kgm2_s = Vec3::Zero();
  double energy_fired_J = 0.0;
};
std::string applied_line(const AppliedPulse& p);
AppliedPulse applied_from_line(const std::string& line, size_t n);

}  // namespace despin::services
