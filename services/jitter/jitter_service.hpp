// despin-jitter adapter: JitterCore over DDS (DESIGN §1, pulse-cycle step 2).
#pragma once

#include <optional>

#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "mission/jitter_core.hpp"
#include "service_shell.hpp"

namespace despin::services {

class JitterService {
  dds::Reader<despin::TwinState> state_in_;                 // TwinState k: which pulse is next
  dds::Writer<despin::PointingDisturbance> disturbance_out_;  // PointingDisturbance k

 public:
  JitterService(dds::Participant& participant, ServiceShell& shell,
                const scenario::LoadedScenario& scn);
  int run();

 private:
  void on_state(const despin::TwinState& s);

  ServiceShell& shell_;
  mission::JitterCore core_;
  ServiceCounters counters_;
  std::optional<despin::PointingDisturbance> last_;  // repeated for a repeated seq / a late reader
};

}  // namespace despin::services
