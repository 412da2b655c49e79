// despin-optimiser adapter: AimOptimiser over DDS (docs/architecture.md, pulse-cycle step 3).
#pragma once

#include <optional>

#include <CLI/CLI.hpp>

#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "mission/cores/target_model.hpp"
#include "optimise/aim_optimiser.hpp"
#include "kit/service_shell.hpp"

namespace despin::services {

struct OptimiserOptions {
  int merit_map_every = 50;  // publish a MeritMap every N pulses (0: never)
  int merit_map_size = 32;   // downsampled to at most n x n
};

class OptimiserService {
  dds::Reader<despin::TwinState> state_in_;    // TwinState k: attitude and rates to aim for
  dds::Writer<despin::AimCommand> aim_out_;    // AimCommand k: beam axis, or hold fire
  dds::Writer<despin::MeritMap> map_out_;      // MeritMap, low rate, for consoles

 public:
  static constexpr const char* kName = "despin-optimiser";
  static const char* const kHelp;  // --help text: what the process does
  using Options = OptimiserOptions;
  static void add_flags(CLI::App& app, Options& options);

  OptimiserService(dds::Participant& participant, ServiceShell& shell,
                   const scenario::LoadedScenario& scn, OptimiserOptions options);
  int run();

 private:
  void on_state(const despin::TwinState& s);
  void publish_map(uint64_t seq, double t_s);

  ServiceShell& shell_;
  OptimiserOptions options_;
  Vec3 laser_position_N_m_;
  mission::TargetModel model_;
  optimise::AimOptimiser core_;
  ServiceCounters counters_;
  std::optional<despin::AimCommand> last_;  // repeated for a repeated seq / a late reader
  uint64_t held_by_operator_ = 0;           // pulses not aimed under the operator's HOLD FIRE
};

}  // namespace despin::services
