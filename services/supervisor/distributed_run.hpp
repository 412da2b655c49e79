// The distributed run behind `despin run SCENARIO --mode distributed`: starts the services the
// topology launches for this run (deploy/topology/despin.topology), announces the scenario,
// waits for discovery, starts the pulse cycle, joins TwinState / AimCommand / PulseResult per
// seq through the same pulse join as the in-process run (closed loop: the plant's truth and
// the resync rows), and stops and reaps the services. Made of small parts: ProcessGroup (the
// children), RunMonitor (the domain), run_report (the figures).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mission/runs/inproc_run.hpp"
#include "supervisor_options.hpp"

namespace despin::services {

// Ctrl-C / SIGTERM during the run: the services were stopped; exit status 130.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DistributedResult {
  mission::RunResult run;  // records, summary inputs, closed loop: resync rows
  nlohmann::json report;   // summary.json "distributed": latencies, deadline misses, rates, services
};

// A run that failed after it started: the error, and what ran until then (the pulses the
// join could complete), for outputs marked incomplete.
class RunFailed : public std::runtime_error {
 public:
  RunFailed(const std::string& what, DistributedResult partial_result)
      : std::runtime_error(what), partial(std::move(partial_result)) {}
  DistributedResult partial;
};

// The services the supervisor starts for this scenario (from the topology), in start order.
std::vector<std::string> services_for(const scenario::LoadedScenario& scn);

// Throws (naming the service) when a binary is missing, a service fails or dies, discovery
// times out or a pulse-cycle sample is lost (RunFailed, with what ran, once the run had started
// and its samples join); Interrupted on SIGINT / SIGTERM.
DistributedResult run_distributed(const scenario::LoadedScenario& scn, const mission::StopRule& stop,
                                  const DistributedOptions& options,
                                  const mission::ProgressFn& progress = {});

}  // namespace despin::services
