// The distributed run behind `despin run SCENARIO --mode distributed` (DESIGN §1): starts the
// four service processes, announces the scenario, waits for discovery, starts the pulse cycle,
// collects TwinState / AimCommand / PulseResult per seq into the same PulseRecords as the
// in-process run (mission::make_record), and stops and reaps the services.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mission/core_configs.hpp"
#include "mission/inproc_run.hpp"
#include "mission/mission_summary.hpp"
#include "mission/pulse_record.hpp"

namespace despin::services {

struct DistributedOptions {
  std::string service_dir;          // despin-* binaries; empty: DESPIN_SERVICE_DIR, else beside despin
  std::string dds_profile;          // empty: FASTRTPS_DEFAULT_PROFILES_FILE, else the loopback default
  int domain_id = -1;               // < 0: DESPIN_DOMAIN_ID (default 0)
  double discovery_timeout_s = 60;  // services must be READY by then
  double stall_timeout_s = 120;     // lockstep: no new pulse for this long is an error
  double replace_grace_s = 0;       // a dead service may be replaced within this (0: fail at once)
  int rt_priority = 0;              // SCHED_FIFO priority for the supervisor and the services (0: off)
  std::string pid_file;             // if set: "name pid" per service, one a line
  std::string record_path;          // if set: despin-recorder records every topic into this MCAP
};

// Ctrl-C / SIGTERM during the run: the services were stopped; exit status 130.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DistributedResult {
  std::vector<mission::PulseRecord> records;
  mission::SummaryInputs summary_inputs;
  nlohmann::json report;  // summary.json "distributed": latencies, deadline misses, rates, services
};

// The four services in start order.
const std::vector<std::string>& service_names();

// Throws (naming the service) when a binary is missing, a service fails or dies, discovery
// times out or a pulse-cycle sample is lost; Interrupted on SIGINT / SIGTERM.
DistributedResult run_distributed(const scenario::LoadedScenario& scn, const mission::StopRule& stop,
                                  const DistributedOptions& options,
                                  const mission::ProgressFn& progress = {});

}  // namespace despin::services
