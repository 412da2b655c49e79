// The whole main() of a service process: run_service<Service>(argc, argv) parses the kit's
// common flags and the service's own, installs the stop signals, creates the participant
// and the shell, obtains the scenario and runs the service until STOP or a signal.
//
// A Service provides:
//   static constexpr const char* kName;       // "despin-twin": process, participant, heartbeat
//   static const char* const kHelp;           // the --help text (the service's usage docs)
//   struct Options;                           // its own flags (kit::NoOptions when none)
//   static void add_flags(CLI::App&, Options&);
//   Service(dds::Participant&, ServiceShell&, const scenario::LoadedScenario&, Options);
//   int run();                                // 0 on a clean stop
// and optionally
//   static std::optional<int> run_subcommand(const Options&);  // a subcommand without DDS
#pragma once

#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>

#include "dds/participant.hpp"
#include "kit/service_shell.hpp"
#include "log/stderr_lines.hpp"
#include "kit/stop_signals.hpp"

namespace despin::services {

struct NoOptions {};

template <class Service>
int run_service(int argc, char** argv) {
  log::whole_lines_on_stderr();  // one stderr shared by the run's processes
  ServiceOptions options;
  typename Service::Options own{};
  CLI::App app{Service::kHelp, Service::kName};
  add_service_flags(app, options);
  Service::add_flags(app, own);
  CLI11_PARSE(app, argc, argv);
  return guarded_service(Service::kName, [&]() -> int {
    if constexpr (requires { Service::run_subcommand(own); }) {
      if (const std::optional<int> rc = Service::run_subcommand(own)) return *rc;
    }
    set_rt_priority(options.rt_priority, Service::kName);
    if (options.security_dir.empty()) {  // said on every start (docs/security.md)
      std::cerr << Service::kName << ": INSECURE: DDS Security is off (no --security-dir; development only: any "
                                     "participant on the domain may publish to this service)" << std::endl;
    }
    Wakeup wakeup;
    StopSignals signals([&](int) { wakeup.request_stop(); });  // before any DDS thread exists
    dds::Participant participant(participant_options(options, Service::kName));
    ServiceShell shell(participant, Service::kName, options, wakeup);
    const auto scn = shell.obtain_scenario();
    Service service(participant, shell, scn, own);
    return service.run();
  });
}

}  // namespace despin::services
