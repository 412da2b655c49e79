// What a subscriber refuses to act on (docs/security.md, "Validation at every subscriber"):
// one check per received sample type, the same in secure and insecure runs. A check returns
// the reason the sample is rejected, or nullopt when it may be used. Pure functions of the
// sample and what the subscriber expects (no DDS entities), unit-tested per reason.
//
// Reasons (the keys of ServiceStatus rejected_reasons and summary.json rejected_samples):
//   non_finite         a NaN or infinite number in the sample
//   non_unit           a direction or quaternion whose norm is not 1 (|norm - 1| > 1e-6)
//   unexpected_seq     a seq other than the one the subscriber expects now
//   wrong_target       a target_id other than the run's
//   oversized          a sequence whose length is not what its header says (MeritMap n·n)
//   scenario_hash      a ScenarioAnnouncement whose text does not have its hash
//   not_allowed        a RunControl the current state does not allow (RESUME when running, ...)
//   unexpected_writer  a sample from a writer the topology does not give this topic
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "despin.h"

namespace despin::services {

using Rejection = std::optional<std::string>;  // the reason, or nullopt: accept

// Norm tolerance of unit vectors and quaternions (the optimiser normalises in double: ~1e-16).
constexpr double kUnitNormTolerance = 1e-6;

// The seqs a subscriber expects: `first` <= seq <= `last` (a lockstep consumer expects one
// seq; a real-time one a few, since pulses may be skipped).
struct SeqWindow {
  uint64_t first = 0;
  uint64_t last = UINT64_MAX;
};

Rejection check_twin_state(const despin::TwinState& s, const std::string& target_id, SeqWindow seqs = {});
Rejection check_aim(const despin::AimCommand& a, const std::string& target_id, SeqWindow seqs = {});
Rejection check_disturbance(const despin::PointingDisturbance& d, const std::string& target_id,
                            SeqWindow seqs = {});
Rejection check_pulse(const despin::PulseResult& r, const std::string& target_id, SeqWindow seqs = {});
Rejection check_measurement(const despin::RotationMeasurement& m, const std::string& target_id);
Rejection check_merit_map(const despin::MeritMap& m, const std::string& target_id);
Rejection check_plant_truth(const despin::PlantTruth& t, const std::string& target_id, SeqWindow seqs = {});
// The FNV-1a 64 of scenario_text must be scenario_hash.
Rejection check_announcement(const despin::ScenarioAnnouncement& a);

// The run state a RunControl is judged against.
struct RunControlState {
  bool started = false;
  bool paused = false;
  bool fire_held = false;  // the operator's HOLD FIRE is on
};
// START and STOP always (a repeated START is a repeat of the latched sample); PAUSE not while
// paused; RESUME not while running; HOLD FIRE not while fire is held, RELEASE FIRE not while it
// is not (before the start any of them starts a late joiner). `target_id` empty: any (before
// the scenario is known).
Rejection check_run_control(const despin::RunControl& c, const std::string& target_id, RunControlState state);

}  // namespace despin::services
