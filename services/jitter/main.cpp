// despin-jitter: the jitter generator process (DESIGN §1). See README.md.
#include "jitter_service.hpp"
#include "service_shell.hpp"

namespace {
constexpr const char* kHelp = R"(despin-jitter: pointing and position disturbances of the pulse cycle (DESIGN §1).

On TwinState k publishes PointingDisturbance k: the two beam-jitter angles (OU processes) and
the servicer and target position errors of pulse k. Every value is a pure function of the
scenario seed and k (counter-based noise), never of timing, so a repeated or late TwinState
gives the same disturbance; the last one is published again for a reader that matches late.)";
}  // namespace

int main(int argc, char** argv) {
  despin::services::ServiceOptions options;
  CLI::App app{kHelp, "despin-jitter"};
  despin::services::add_service_flags(app, options);
  CLI11_PARSE(app, argc, argv);
  return despin::services::guarded_service("despin-jitter", [&] {
    despin::services::set_rt_priority(options.rt_priority, "despin-jitter");
    despin::services::Wakeup wakeup;
    despin::services::StopSignals signals([&](int) { wakeup.request_stop(); });
    despin::dds::Participant participant(despin::services::participant_options(options, "despin-jitter"));
    despin::services::ServiceShell shell(participant, "despin-jitter", options, wakeup);
    const auto scn = shell.obtain_scenario();
    despin::services::JitterService service(participant, shell, scn);
    return service.run();
  });
}
