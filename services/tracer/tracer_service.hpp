// despin-tracer adapter: AblationTracer over DDS (docs/architecture.md, pulse-cycle step 4).
#pragma once

#include <map>
#include <optional>

#include <CLI/CLI.hpp>

#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "mission/cores/firing_chain.hpp"
#include "mission/cores/target_model.hpp"
#include "kit/run_service.hpp"
#include "kit/service_shell.hpp"

namespace despin::services {

class TracerService {
  dds::Reader<despin::TwinState> state_in_;                  // TwinState k: attitude at pulse k
  dds::Reader<despin::AimCommand> aim_in_;                   // AimCommand k: beam axis or hold fire
  dds::Reader<despin::PointingDisturbance> disturbance_in_;  // PointingDisturbance k: jitter, offsets
  dds::Writer<despin::PulseResult> pulse_out_;               // PulseResult k: Δp, ΔL, energies

 public:
  static constexpr const char* kName = "despin-tracer";
  static const char* const kHelp;  // --help text: what the process does
  using Options = NoOptions;
  static void add_flags(CLI::App& app, Options& options);

  TracerService(dds::Participant& participant, ServiceShell& shell,
                const scenario::LoadedScenario& scn, Options options = {});
  int run();

 private:
  bool take_inputs();      // true if anything arrived
  void fire_ready();       // fires the newest seq with all three inputs
  void repeat_if_done(uint64_t seq);

  ServiceShell& shell_;
  mission::TargetModel model_;
  mission::FiringChain firing_;  // steering + fired beam, exactly as in-process
  ServiceCounters counters_;
  // Inputs by seq until all three of a pulse are here (matched by seq, not by arrival).
  std::map<uint64_t, despin::TwinState> states_;
  std::map<uint64_t, despin::AimCommand> aims_;
  std::map<uint64_t, despin::PointingDisturbance> disturbances_;
  std::optional<despin::PulseResult> last_;  // repeated when its inputs come again
};

}  // namespace despin::services
