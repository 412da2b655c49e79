// despin-twin: the twin propagator process (DESIGN §1). See README.md.
#include "service_shell.hpp"
#include "twin_service.hpp"

namespace {
constexpr const char* kHelp = R"(despin-twin: twin propagator of the de-spin pulse cycle (DESIGN §1).

Publishes TwinState k (attitude, angular velocity and momentum just before pulse k), waits for
PulseResult k from despin-tracer, applies its angular impulse, propagates torque-free to pulse
k+1 and publishes TwinState k+1. It knows the run's stop rule and flags the last state
end_of_run. Pacing comes from the scenario's run.pacing: lockstep waits for every PulseResult
(deterministic); realtime / scaled publish on the wall clock at f_rep (x time_scale), and a
PulseResult that is late or missing at the next slot is a counted deadline miss applied as a
held pulse (zero impulse). Peers' heartbeats (ServiceStatus) are watched: a vanished service
is reported; in lockstep the run waits for a replacement and republishes the current state
when one appears.)";
}  // namespace

int main(int argc, char** argv) {
  despin::services::ServiceOptions options;
  despin::services::TwinOptions twin;
  CLI::App app{kHelp, "despin-twin"};
  despin::services::add_service_flags(app, options);
  app.add_option("--peer-timeout", twin.peer_timeout_s,
                 "seconds without a heartbeat after which a peer counts as vanished")
      ->check(CLI::PositiveNumber);
  app.add_option("--resend-after", twin.resend_after_s,
                 "lockstep: republish TwinState k when PulseResult k is this many seconds late")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  return despin::services::guarded_service("despin-twin", [&] {
    despin::services::set_rt_priority(options.rt_priority, "despin-twin");
    despin::services::Wakeup wakeup;
    despin::services::StopSignals signals([&](int) { wakeup.request_stop(); });
    despin::dds::Participant participant(despin::services::participant_options(options, "despin-twin"));
    despin::services::ServiceShell shell(participant, "despin-twin", options, wakeup);
    const auto scn = shell.obtain_scenario();
    despin::services::TwinService service(participant, shell, scn, twin);
    return service.run();
  });
}
