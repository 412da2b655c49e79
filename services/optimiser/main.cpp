// despin-optimiser: the aim optimiser process (DESIGN §1). See README.md.
#include "optimiser_service.hpp"
#include "service_shell.hpp"

namespace {
constexpr const char* kHelp = R"(despin-optimiser: aim selection of the pulse cycle (DESIGN §1, paper §4.2, §5.2, §5.3).

On TwinState k renders the merit maps of the target as seen from the laser, applies the
scenario's merit expression (and, in robust mode, erosion and low-pass by the jitter RMS of
the scenario), and publishes AimCommand k: the beam axis in N and the aim point in B, or hold
fire when no pixel is aimable. Every --merit-map-every pulses it also publishes a downsampled
MeritMap for consoles. A repeated TwinState k gives the same AimCommand k again.)";
}  // namespace

int main(int argc, char** argv) {
  despin::services::ServiceOptions options;
  despin::services::OptimiserOptions opt;
  CLI::App app{kHelp, "despin-optimiser"};
  despin::services::add_service_flags(app, options);
  app.add_option("--merit-map-every", opt.merit_map_every, "publish a MeritMap every N pulses (0: never)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--merit-map-size", opt.merit_map_size, "MeritMap downsampled to at most N x N")
      ->check(CLI::Range(1, 4096));
  CLI11_PARSE(app, argc, argv);
  return despin::services::guarded_service("despin-optimiser", [&] {
    despin::services::set_rt_priority(options.rt_priority, "despin-optimiser");
    despin::services::Wakeup wakeup;
    despin::services::StopSignals signals([&](int) { wakeup.request_stop(); });
    despin::dds::Participant participant(despin::services::participant_options(options, "despin-optimiser"));
    despin::services::ServiceShell shell(participant, "despin-optimiser", options, wakeup);
    const auto scn = shell.obtain_scenario();
    despin::services::OptimiserService service(participant, shell, scn, opt);
    return service.run();
  });
}
