// despin-tracer: the ablation tracer process (DESIGN §1). See README.md.
#include "service_shell.hpp"
#include "tracer_service.hpp"

namespace {
constexpr const char* kHelp = R"(despin-tracer: what each laser pulse does to the target (DESIGN §1, §3).

Matches TwinState k, AimCommand k and PointingDisturbance k by seq (not by arrival order),
fires the scenario's ray bundle along the disturbed beam against the target mesh (Embree,
first hits, per-ray coupling) and publishes PulseResult k: linear and angular impulse in N and
B, the energy split, hits, peak fluence and mean coupling; a held AimCommand gives a held,
all-zero PulseResult. A restarted tracer picks up the current pulse: its peers publish their
current sample again when its readers match.)";
}  // namespace

int main(int argc, char** argv) {
  despin::services::ServiceOptions options;
  CLI::App app{kHelp, "despin-tracer"};
  despin::services::add_service_flags(app, options);
  CLI11_PARSE(app, argc, argv);
  return despin::services::guarded_service("despin-tracer", [&] {
    despin::services::set_rt_priority(options.rt_priority, "despin-tracer");
    despin::services::Wakeup wakeup;
    despin::services::StopSignals signals([&](int) { wakeup.request_stop(); });
    despin::dds::Participant participant(despin::services::participant_options(options, "despin-tracer"));
    despin::services::ServiceShell shell(participant, "despin-tracer", options, wakeup);
    const auto scn = shell.obtain_scenario();
    despin::services::TracerService service(participant, shell, scn);
    return service.run();
  });
}
