// The twin's checkpoint file: the last applied state of a lockstep run, so that a despin-twin
// killed mid-run and started again (--checkpoint PATH) continues bit-identically
// (docs/faults.md). Written before every TwinState is published, as text with every double in
// hexadecimal floating point (exact), to PATH.tmp and renamed over PATH: a kill leaves either
// the previous or the new checkpoint, never half of one. No fsync: it survives the death of
// the process, not of the machine.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "physics/units.hpp"  // Vec3, Quat

namespace despin::services {

struct TwinCheckpoint {
  std::string target_id;      // the run it belongs to (the supervisor's --target-id)
  std::string scenario_hash;  // ... and its scenario
  uint64_t seq = 0;           // the state just before pulse seq
  Quat q_BN = Quat::Identity();
  Vec3 omega_BN_B_rad_s = Vec3::Zero();
  uint64_t pulses_applied = 0;
};

// Throws std::runtime_error "<path>: cannot write the twin checkpoint: <reason>".
void write_twin_checkpoint(const std::string& path, const TwinCheckpoint& c);
// nullopt when PATH does not exist; throws std::runtime_error "<path>: line N: <problem>" when
// it exists but is not a checkpoint.
std::optional<TwinCheckpoint> read_twin_checkpoint(const std::string& path);

}  // namespace despin::services
