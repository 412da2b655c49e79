// despin run SCENARIO --mode inproc|distributed: the mission run with its outputs in OUT/.
// Both modes write the same summary.json, pulses.csv and plots; distributed adds "mode":
// "distributed" and a "distributed" block (latencies, deadline misses, services).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "cmd_run_capture.hpp"
#include "scenario/scenario_defaults.hpp"
#include "mission/estimation/estimator_config.hpp"
#include "mission/runs/inproc_run.hpp"
#include "mission/outputs/mission_outputs.hpp"
#include "mission/outputs/mission_summary.hpp"
#include "mission/outputs/resync_outputs.hpp"
#include "distributed_run.hpp"
#include "security/default_pki.hpp"

namespace despin::cli {

namespace {
struct RunArgs {
  ScenarioArgs scenario;
  std::string mode = "inproc";
  // Kept as text and applied as scenario overrides, so the scenario validator parses and
  // bounds them exactly as it bounds the file's values (no wrap of "-1" into 2^64 - 1, no
  // rounding of 1e-7 to "0.000000").
  std::string pulses, revolutions, duration_s;
  bool until_capture = false;
  std::string seed;
  std::string out;
  bool no_plots = false;
  bool no_record = false;  // distributed: skip OUT/run.mcap
  std::vector<double> map_pictures_at_s;  // in-process: merit-map pictures at these times
  std::string pacing;  // lockstep | realtime | scaled (default: the scenario's)
  double time_scale = 0.0;
  services::DistributedOptions distributed;
  bool insecure = false;  // distributed: no DDS Security (development); else --security-dir or the default PKI
  CaptureArgs capture;  // in-process --until-capture: the whole de-spin from the response model
};

// A progress bar on a terminal; nothing otherwise.
class ProgressBar {
 public:
  ProgressBar() : tty_(isatty(STDERR_FILENO) != 0) {}
  void operator()(uint64_t done, uint64_t total) {
    if (!tty_ || total == 0) return;
    const int pct = static_cast<int>(100 * done / total);
    if (pct == last_ && done != total) return;
    last_ = pct;
    const int w = 40, fill = pct * w / 100;
    std::fprintf(stderr, "\r[%.*s%*s] %3d%% %llu/%llu pulses", fill,
                 "########################################", w - fill, "", pct,
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total));
    if (done == total) std::fprintf(stderr, "\n");
  }

 private:
  bool tty_;
  int last_ = -1;
};

// Refuses, before any work, an output folder that is a file or whose summary.json or
// pulses.csv is taken by a directory (a long run would otherwise fail only at its end).
void require_writable_outputs(const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(out_dir, ec) && !fs::is_directory(out_dir, ec))
    throw std::runtime_error("run.output_dir = '" + out_dir + "': exists and is not a directory");
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error("run.output_dir = '" + out_dir + "': cannot create: " + ec.message());
  for (const char* name : {"summary.json", "pulses.csv"}) {
    const std::string p = out_dir + "/" + name;
    if (fs::is_directory(p, ec))
      throw std::runtime_error(p + ": a directory is in the way of the output file; remove it or choose another --out");
  }
}

// The whole run; throws on any error (services::Interrupted on Ctrl-C in distributed mode).
int run_mission(const RunArgs& args, CLI::App* cmd) {
  const RunArgs* a = &args;
  std::vector<scenario::Override> extra;
  if (cmd->count("--pulses")) extra.push_back({"run.pulses", a->pulses});
  if (cmd->count("--revolutions")) extra.push_back({"run.revolutions", a->revolutions});
  if (cmd->count("--duration")) extra.push_back({"run.duration_s", a->duration_s});
  if (a->until_capture) extra.push_back({"run.until_capture", "true"});
  if (cmd->count("--seed")) extra.push_back({"run.seed", a->seed});
  if (!a->out.empty()) extra.push_back({"run.output_dir", a->out});
  if (a->mode == "distributed") extra.push_back({"run.mode", "RUN_MODE_DISTRIBUTED"});
  if (!a->pacing.empty()) {
    const std::string p = a->pacing == "lockstep" ? "PACING_LOCKSTEP"
                          : a->pacing == "realtime" ? "PACING_REALTIME" : "PACING_SCALED";
    extra.push_back({"run.pacing", p});
  }
  if (cmd->count("--time-scale")) extra.push_back({"run.time_scale", std::to_string(a->time_scale)});
  const auto scn = a->scenario.load(extra);
  const bool distributed = scn.proto.run().mode() == scenario::RUN_MODE_DISTRIBUTED;
  // Secure by default (docs/security.md): --security-dir, else the default PKI, which must
  // exist; only --insecure runs without DDS Security. Checked before any output is touched.
  services::DistributedOptions dist = a->distributed;
  if (distributed && !a->insecure && dist.security_dir.empty()) {
    dist.security_dir = security::default_pki_dir();
    security::require_pki(dist.security_dir);
  }
  const std::string out_dir = scn.proto.run().output_dir();
  require_writable_outputs(out_dir);

  const mission::StopRule stop = mission::stop_rule(scn);
  const bool whole_despin = !distributed && stop.until_capture && mission::resync_policy(scn) == mission::ResyncPolicy::kNone;
  for (const char* flag : {"--exact", "--rows", "--model-cache", "--no-model-cache", "--exact-windows", "--window-samples",
                           "--max-cells", "--coarse-azimuth-nodes", "--tie-rings"}) {
    if (!whole_despin && cmd->count(flag)) {
      throw std::invalid_argument(std::string(flag) + ": only for an in-process, open-loop --until-capture run");
    }
  }
  if (whole_despin) {
    if (!a->map_pictures_at_s.empty()) throw std::invalid_argument("--map-pictures-at: not with --until-capture");
    if (cmd->count("--coarse-azimuth-nodes") && !a->capture.tie_rings) {
      throw std::invalid_argument("--coarse-azimuth-nodes: only with --tie-rings (the growing lattices' cells)");
    }
    if (a->capture.coarse_azimuth_nodes != 0 && a->capture.coarse_azimuth_nodes < 4) {
      throw std::invalid_argument("--coarse-azimuth-nodes " + std::to_string(a->capture.coarse_azimuth_nodes) +
                                  ": a cell needs at least 4 azimuth nodes (0: the model's own)");
    }
    CaptureArgs c = a->capture;
    c.no_plots = a->no_plots;
    std::vector<scenario::Override> first = mission_cycle_overrides();
    // The 30-day safety bound of a scenario is shorter than DMSP's de-spin: a whole de-spin
    // raises a bound left at its default to one year (docs/forecast.md).
    if (scn.proto.run().max_duration_s() == scenario::defaults::kMaxDuration_s) {
      first.push_back({"run.max_duration_s", "31536000"});
    }
    return run_capture(a->scenario.load(extra, first), c);
  }
  ProgressBar bar;
  const mission::ProgressFn progress = [&](uint64_t d, uint64_t t) { bar(d, t); };
  if (distributed && !a->map_pictures_at_s.empty()) {
    throw std::invalid_argument("--map-pictures-at: in-process runs only (use --mode inproc)");
  }
  mission::RunResult result;
  nlohmann::json distributed_report;
  std::string failure;  // a distributed run that failed after it started
  if (distributed) {
    services::DistributedOptions options = dist;
    if (!a->no_record) options.record_path = out_dir + "/run.mcap";
    if (options.console) options.console_counters_path = out_dir + "/console.json";
    // Where despin-twin keeps its last applied state for a restart (docs/faults.md): fresh
    // for every run, removed after a good one.
    options.twin_checkpoint = out_dir + "/twin.checkpoint";
    options.plant_journal = out_dir + "/plant.journal";
    std::filesystem::remove(options.twin_checkpoint);
    std::filesystem::remove(options.plant_journal);
    if (a->insecure) {
      std::cerr << "despin run: INSECURE: DDS Security is off (--insecure, for development only: any participant "
                   "on the domain may command the laser; docs/security.md)" << std::endl;
    } else {
      std::cerr << "despin run: DDS Security on (identities, permissions and governance from "
                << options.security_dir << ")" << std::endl;
    }
    try {
      auto d = services::run_distributed(scn, stop, options, progress);
      result = std::move(d.run);
      distributed_report = std::move(d.report);
      std::filesystem::remove(options.twin_checkpoint);
      std::filesystem::remove(options.plant_journal);
    } catch (services::RunFailed& f) {
      // Outputs of what ran, marked incomplete; the error is raised after they are written.
      failure = f.what();
      result = std::move(f.partial.run);
      distributed_report = std::move(f.partial.report);
    }
  } else {
    const mission::TargetModel model(scn);
    mission::require_laser_outside_target(scn, model);
    mission::MapPictureRequest pictures{{}, out_dir + "/maps"};
    for (double t : a->map_pictures_at_s) {
      pictures.seqs.push_back(static_cast<uint64_t>(std::llround(t * scn.rep_rate_hz)));
    }
    result = mission::run_inproc(scn, model, stop, scn.proto.run().seed(), progress,
                                 pictures.seqs.empty() ? nullptr : &pictures);
  }
  const std::vector<mission::PulseRecord>& records = result.records;
  const mission::SummaryInputs& summary_inputs = result.summary_inputs;
  nlohmann::json resync_report;  // closed loop (scenario resync policy other than none), both modes
  if (!result.resync.empty()) {
    mission::write_resync_csv(result.resync, out_dir + "/resync.csv");
    if (!a->no_plots) mission::write_resync_plots(result.resync, result.resync_stats.true_coupling_scale, out_dir);
    resync_report = mission::resync_json(result.resync, result.resync_stats);
  }
  const auto summary = mission::summarise(records, summary_inputs);
  nlohmann::json j = mission::to_json(summary);
  j["scenario"] = scn.source_path;
  j["scenario_hash"] = scn.hash;
  j["mode"] = distributed ? "distributed" : "inproc";
  j["seed"] = scn.proto.run().seed();
  if (distributed) j["distributed"] = distributed_report;
  if (!resync_report.is_null()) j["resync"] = resync_report;
  if (!failure.empty()) {
    j["complete"] = false;
    j["failure"] = failure;
  } else if (distributed_report.contains("operator") && distributed_report["operator"].value("stopped", false)) {
    j["complete"] = false;  // ended by the operator's STOP (docs/console.md): what ran, exit 0
    j["stop_reason"] = "operator_stop";
  }
  mission::write_pulses_csv(records, out_dir + "/pulses.csv");
  if (!a->no_plots) mission::write_mission_plots(records, out_dir);
  mission::write_summary_json(j, out_dir + "/summary.json");
  if (!failure.empty()) {
    throw std::runtime_error(failure + "; the " + std::to_string(records.size()) + " pulses that ran are in " +
                             out_dir + "/pulses.csv and summary.json (\"complete\": false)");
  }
  std::cout << j.dump(2) << std::endl;
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "run a de-spin mission and write OUT/summary.json, pulses.csv, plots");
  a->scenario.add_to(*cmd);
  cmd->add_option("--mode", a->mode, "inproc (cores in one process) or distributed (DDS services)")
      ->check(CLI::IsMember({"inproc", "distributed"}));
  auto* g = cmd->add_option_group("stop", "stop condition (default: the scenario's)");
  g->add_option("--pulses", a->pulses, "number of pulse periods (integer >= 1)");
  g->add_option("--revolutions", a->revolutions, "revolutions of the initial spin");
  g->add_option("--duration", a->duration_s, "simulated seconds");
  g->add_flag("--until-capture", a->until_capture, "until the rate is below the capture rate");
  g->require_option(0, 1);
  cmd->add_flag("--exact", a->capture.exact,
                "--until-capture: every pulse through the exact cycle instead of the response model (slow; for comparisons)");
  cmd->add_option("--rows", a->capture.rows, "--until-capture: pulses.csv rows, per-pulse or per-revolution (default; the first pulse of each)")
      ->check(CLI::IsMember({"per-pulse", "per-revolution"}));
  cmd->add_option("--model-cache", a->capture.model_cache,
                  "--until-capture: folder of cached response models (default: $XDG_CACHE_HOME/despin, else ~/.cache/despin)");
  cmd->add_flag("--no-model-cache", a->capture.no_model_cache, "--until-capture: build the response model, do not cache it");
  cmd->add_flag("--tie-rings", a->capture.tie_rings,
                "--until-capture: the model reads tie cells within 0.02 deg of alignment and rings of them out to 0.5 deg "
                "while the attitude circles it (follows the nutation the exact cycle pumps), and lookup lattices that "
                "grow with the nutation's sweep (2 x 1 deg from 4 deg, 4 x 2 deg from 8 deg; docs/forecast.md)");
  cmd->add_option("--coarse-azimuth-nodes", a->capture.coarse_azimuth_nodes,
                  "--tie-rings: azimuth nodes of the nutating lattices' cells (default 0: the model's 1021)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--exact-windows", a->capture.exact_windows,
                  "--until-capture: exact windows checking the model, from the start to near capture (default 5; 0 = none)")
      ->check(CLI::Range(0, 100));
  cmd->add_option("--window-samples", a->capture.window_samples,
                  "--until-capture: pulses per exact window at least (whole revolutions at shifted phases; default 1520)")
      ->check(CLI::Range(1, 10000000));
  cmd->add_option("--max-cells", a->capture.max_cells,
                  "--until-capture: stop (stop_reason cell_limit) rather than build more than N response-model cells "
                  "in this run (default 0: no limit)")
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--seed", a->seed, "random seed, an integer in [0, 2^64) (default: the scenario's)");
  cmd->add_option("--out", a->out, "output folder (default: the scenario's run.output_dir)");
  cmd->add_flag("--no-plots", a->no_plots, "skip the PNG plots");
  cmd->add_flag("--no-record", a->no_record,
                "distributed: do not record the run (default: despin-recorder writes OUT/run.mcap)");
  cmd->add_flag("--console", a->distributed.console,
                "distributed: start despin-console for the run and print its URL (docs/console.md)");
  cmd->add_option("--console-port", a->distributed.console_port, "distributed: the console's port (default 8765)")
      ->check(CLI::Range(1, 65535));
  cmd->add_flag("--console-attached", a->distributed.console_attached,
                "distributed: a despin-console started by hand takes part: the services wait for its readers");
  cmd->add_option("--map-pictures-at", a->map_pictures_at_s,
                  "in-process: write merit and ΔL map pictures (paper Figs. 2, 6, 8) at these simulated times [s] "
                  "into OUT/maps/, e.g. --map-pictures-at 2")
      ->delimiter(',')->check(CLI::NonNegativeNumber);
  cmd->add_option("--pacing", a->pacing, "distributed: lockstep, realtime or scaled (default: the scenario's run.pacing)")
      ->check(CLI::IsMember({"lockstep", "realtime", "scaled"}));
  cmd->add_option("--time-scale", a->time_scale, "scaled pacing: wall-clock speed-up factor (> 0)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--service-dir", a->distributed.service_dir,
                  "distributed: folder of the despin-* binaries (default: DESPIN_SERVICE_DIR, else beside despin)");
  cmd->add_option("--dds-profile", a->distributed.dds_profile,
                  "distributed: Fast DDS profile file (default: FASTRTPS_DEFAULT_PROFILES_FILE, else the loopback profile)");
  cmd->add_option("--discovery-timeout", a->distributed.timeouts.discovery_s,
                  "distributed: seconds for the services to become ready")->check(CLI::PositiveNumber);
  cmd->add_option("--stall-timeout", a->distributed.timeouts.stall_s,
                  "distributed: seconds without a new pulse after which the run fails")->check(CLI::PositiveNumber);
  cmd->add_option("--replace-grace", a->distributed.timeouts.replace_grace_s,
                  "distributed: seconds a dead service may take to be replaced (by hand) before the run fails; 0 = fail at once")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--rt-priority", a->distributed.rt_priority,
                  "distributed: SCHED_FIFO priority 1..99 for the supervisor and the services (0: normal; needs CAP_SYS_NICE)")
      ->check(CLI::Range(0, 99));
  cmd->add_flag("--latency-probe", a->distributed.latency_probe,
                "distributed, real time: measure the machine's own wakeup latency beside the run (one SCHED_FIFO "
                "thread per CPU at --rt-priority, 1 ms) and class each deadline miss as coincident with a machine "
                "stall or the software's own (summary.json distributed.machine_latency; docs/hil.md)");
  cmd->add_option("--pid-file", a->distributed.pid_file, "distributed: write 'name pid' of every service here");
  cmd->add_option("--hosts", a->distributed.hosts_file,
                  "distributed: rig file of deploy/hosts/netns-hosts.sh: every process runs in its host's network "
                  "namespace with that host's LAN profile (docs/hil.md)")->check(CLI::ExistingFile);
  cmd->add_option("--place", a->distributed.place,
                  "distributed, with --hosts: PROCESS=HOST moves a process to another host of the rig (repeatable)");
  auto* sec = cmd->add_option("--security-dir", a->distributed.security_dir,
                  "distributed: DDS Security for every participant, identities from this "
                  "deploy/security/make-pki.sh directory (default: $DESPIN_PKI_DIR, else <prefix>/etc/despin/pki "
                  "beside bin/; docs/security.md)");
  cmd->add_flag("--insecure", a->insecure,
                "distributed: no DDS Security, for development only (any participant on the domain may command "
                "the laser); every process says INSECURE when it starts")->excludes(sec);
  cmd->callback([a, cmd, &run] {
    run = [a, cmd] {
      return guarded("run", [&] {
        try {
          return run_mission(*a, cmd);
        } catch (const services::Interrupted& e) {
          std::cerr << "despin run: " << e.what() << std::endl;
          return 130;
        }
      });
    };
  });
}

}  // namespace despin::cli
