// despin-jitter adapter: JitterCore over DDS (docs/architecture.md, pulse-cycle step 2).
#pragma once

#include <optional>

#include <CLI/CLI.hpp>

#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "mission/cores/jitter_core.hpp"
#include "kit/run_service.hpp"
#include "kit/service_shell.hpp"

namespace despin::services {

class JitterService {
  dds::Reader<despin::TwinState> state_in_;                 // TwinState k: which pulse is next
  dds::Writer<despin::PointingDisturbance> disturbance_out_;  // PointingDisturbance k

 public:
  static constexpr const char* kName = "despin-jitter";
  static const char* const kHelp;  // --help text: what the process does
  using Options = NoOptions;
  static void add_flags(CLI::App& app, Options& options);

  JitterService(dds::Participant& participant, ServiceShell& shell,
                const scenario::LoadedScenario& scn, Options options = {});
  int run();

 private:
  void on_state(const despin::TwinState& s);

  ServiceShell& shell_;
  mission::JitterCore core_;
  ServiceCounters counters_;
  std::optional<despin::PointingDisturbance> last_;  // repeated for a repeated seq / a late reader
};

}  // namespace despin::services
