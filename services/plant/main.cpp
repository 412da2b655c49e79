// despin-plant: the truth world of closed-loop runs (issue 7). See README.md.
#include <CLI/CLI.hpp>

#include <iostream>

#include "closed_loop_command.hpp"
#include "plant_service.hpp"
#include "service_shell.hpp"
#include "stop_signals.hpp"

namespace {
constexpr const char* kHelp = R"(despin-plant: the truth world of closed-loop runs (issue 7, docs/resync.md).

The target as it really is (the scenario's resync.plant overrides: true coupling scale, inertia,
initial rate error) and its sensors (resync.rate / attitude / spin_period: noise, bias, rate,
latency), measuring what happens and publishing RotationMeasurement for the twin.

Without a subcommand it is a service of the distributed run: it obtains the announced scenario,
fires every pulse of the onboard chain (AimCommand + PointingDisturbance of each seq) on the
true state with the true coupling scale, and publishes its sensors' RotationMeasurement (each
at its pulse instant + latency, by the plant's mission time). --feed also publishes a
measurement file (docs/resync.md), at its arrival times.

  closed-loop   the whole closed loop in one process (twin estimator, optimiser, plant),
                writing summary.json, pulses.csv, resync.csv and the convergence plots)";
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kHelp, "despin-plant"};
  app.require_subcommand(0, 1);
  despin::services::ServiceOptions options;
  despin::services::PlantOptions plant;
  despin::services::add_service_flags(app, options);
  app.add_option("--feed", plant.feed_csv, "also publish this measurement CSV (docs/resync.md)");
  app.add_flag("--no-sensors", plant.no_sensors, "publish only the --feed file, no sensor samples");
  app.add_option("--report", plant.report,
                 "write a JSON comparing the twin's last state with the truth at the end of the run");
  despin::services::ClosedLoopOptions cl;
  auto* loop = app.add_subcommand("closed-loop", "run the closed loop in one process and write its outputs");
  loop->add_option("--scenario", cl.scenario, "scenario file (.pbtxt) with a resync block")->required();
  loop->add_option("--set", cl.sets, "override a scenario field: path=value (repeatable)");
  loop->add_option("--out", cl.out_dir, "output directory (default: the scenario's run.output_dir)");
  CLI11_PARSE(app, argc, argv);
  if (loop->parsed()) {
    try {
      return despin::services::run_closed_loop_command(cl);
    } catch (const std::exception& e) {
      std::cerr << "despin-plant: " << e.what() << std::endl;
      return 1;
    }
  }
  return despin::services::guarded_service("despin-plant", [&] {
    despin::services::Wakeup wakeup;
    despin::services::StopSignals signals([&](int) { wakeup.request_stop(); });
    despin::dds::Participant participant(despin::services::participant_options(options, "despin-plant"));
    despin::services::ServiceShell shell(participant, "despin-plant", options, wakeup);
    const auto scn = shell.obtain_scenario();
    despin::services::PlantService service(participant, shell, scn, plant);
    return service.run();
  });
}
