#include "plant_service.hpp"

#include "wire/sample_checks.hpp"

#include "closed_loop_command.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "wire/measurement_wire.hpp"
#include "mission/runs/closed_loop_run.hpp"
#include "wire/plant_truth_wire.hpp"
#include "wire/wire_convert.hpp"
#include "plant_journal.hpp"

namespace despin::services {

const char* const PlantService::kHelp = R"(despin-plant: the truth world of closed-loop runs (docs/resync.md).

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

void PlantService::add_flags(CLI::App& app, Options& options) {
  app.add_option("--feed", options.feed_csv, "also publish this measurement CSV (docs/resync.md)");
  app.add_flag("--no-sensors", options.no_sensors, "publish only the --feed file, no sensor samples");
  app.add_option("--report", options.report,
                 "write a JSON comparing the twin's last state with the truth at the end of the run");
  app.add_option("--journal", options.journal,
                 "durable state: every fired pulse is appended here; a plant started with the journal of "
                 "its run resumes where the last one stopped (docs/faults.md)");
  app.require_subcommand(0, 1);
  auto* loop = app.add_subcommand("closed-loop", "run the closed loop in one process and write its outputs");
  loop->add_option("--scenario", options.closed_loop.scenario, "scenario file (.pbtxt) with a resync block")->required();
  loop->add_option("--set", options.closed_loop.sets, "override a scenario field: path=value (repeatable)");
  loop->add_option("--out", options.closed_loop.out_dir, "output directory (default: the scenario's run.output_dir)");
  options.closed_loop_command = loop;
}

std::optional<int> PlantService::run_subcommand(const Options& options) {
  if (options.closed_loop_command == nullptr || !options.closed_loop_command->parsed()) return std::nullopt;
  return run_closed_loop_command(options.closed_loop);
}

PlantService::PlantService(dds::Participant& participant, ServiceShell& shell,
                           const scenario::LoadedScenario& scn, PlantOptions options)
    : aim_in_(participant), disturbance_in_(participant), twin_in_(participant),
      measurement_out_(participant), truth_out_(participant), shell_(shell), options_(std::move(options)), scenario_hash_(scn.hash), model_(scn),
      plant_([&] {
        auto c = mission::plant_config(scn, model_, scn.proto.run().seed());
        if (options_.no_sensors) c.rate.rate_hz = c.attitude.rate_hz = c.spin_period.rate_hz = 0.0;
        return c;
      }()),
      firing_(scn, model_) {
  counters_.rejected.set_who(kName);
  shell_.accept_topology_writers(aim_in_);
  shell_.accept_topology_writers(disturbance_in_);
  shell_.accept_topology_writers(twin_in_);
  aim_in_.on_data([this] { shell_.wakeup().notify(); });
  disturbance_in_.on_data([this] { shell_.wakeup().notify(); });
  twin_in_.on_data([this] { shell_.wakeup().notify(); });
  if (!options_.feed_csv.empty()) file_ = mission::read_measurement_csv(options_.feed_csv);
}

void PlantService::take_inputs() {
  const std::string& id = shell_.target_id();
  const uint64_t now = plant_.state().seq;
  const auto aim_check = [&](const despin::AimCommand& a) -> Rejection {
    return a.seq() < now && a.target_id() == id ? Rejection("") : check_aim(a, id);  // "": a repeat
  };
  while (auto a = take_valid(aim_in_, counters_.rejected, aim_check)) {
    ++counters_.samples_in;
    aims_[a->seq()] = std::move(*a);
  }
  const auto disturbance_check = [&](const despin::PointingDisturbance& d) -> Rejection {
    return d.seq() < now && d.target_id() == id ? Rejection("") : check_disturbance(d, id);
  };
  while (auto d = take_valid(disturbance_in_, counters_.rejected, disturbance_check)) {
    ++counters_.samples_in;
    disturbances_[d->seq()] = std::move(*d);
  }
  const auto state_check = [&](const despin::TwinState& s) { return check_twin_state(s, id); };
  while (auto got = take_valid(twin_in_, counters_.rejected, state_check)) {
    despin::TwinState& s = *got;
    if (!have_twin_ || s.seq() >= last_twin_.seq()) last_twin_ = std::move(s);
    have_twin_ = true;
  }
}

void PlantService::measure(bool replay) {
  const mission::TwinState truth = plant_.state();
  truth_[truth.seq] = truth;
  while (truth_.size() > 4096) truth_.erase(truth_.begin());
  plant_.sample();
  auto due = plant_.deliver(truth.t_s);
  while (next_file_ < file_.size() && file_[next_file_].arrival_s <= truth.t_s + 1e-9)
    due.push_back(file_[next_file_++].m);
  last_delivery_.clear();
  for (const auto& m : due) last_delivery_.push_back(to_wire(m, shell_.target_id()));
  published_ += due.size();
  last_delivery_.push_back(delivery_marker(truth.seq, truth.t_s, shell_.target_id()));
  counters_.last_seq = truth.seq;
  counters_.t_s = truth.t_s;
  if (replay) return;
  for (const auto& m : last_delivery_) measurement_out_.write(m);
  counters_.samples_out += due.size();
}

void PlantService::publish_last_delivery() {
  if (last_truth_) truth_out_.write(*last_truth_);  // the supervisor ignores a repeat
  for (const auto& m : last_delivery_) measurement_out_.write(m);  // the twin too
}

void PlantService::resume_from_journal() {
  journal_.emplace(options_.journal, std::string(kName) + " " + shell_.target_id() + " " + scenario_hash_);
  if (journal_->other_run())
    std::cerr << shell_.name() << ": " << options_.journal << " belonged to another run; starting afresh" << std::endl;
  measure(true);  // the state before pulse 0
  const double k = plant_.config().coupling_scale;
  size_t n = 1;
  for (const std::string& line : journal_->entries()) {
    const PlantJournalEntry e = from_journal_line(line, ++n);
    const mission::TwinState truth = plant_.state();
    if (e.seq != truth.seq)
      throw std::runtime_error(options_.journal + ": line " + std::to_string(n) + ": pulse " + std::to_string(e.seq) +
                               " where the plant is at " + std::to_string(truth.seq));
    const std::optional<trace::PulseOutput> real =
        e.traced ? std::optional(mission::scaled_by_coupling(*e.traced, k)) : std::nullopt;
    last_truth_ = to_wire(truth, k, real ? &*real : nullptr, false, shell_.target_id());
    plant_.step(e.traced ? e.traced->delta_L_N_kgm2_s : Vec3::Zero());
    measure(true);
  }
  if (!journal_->entries().empty())
    std::cerr << shell_.name() << ": resuming from " << options_.journal << " at seq " << plant_.state().seq << " ("
              << journal_->entries().size() << " pulses fired)" << std::endl;
}

void PlantService::advance() {
  for (;;) {
    const mission::TwinState truth = plant_.state();
    auto a = aims_.find(truth.seq);
    auto d = disturbances_.find(truth.seq);
    if (a == aims_.end() || d == disturbances_.end()) return;
    // The onboard chain's commanded aim and disturbance, fired on the true attitude.
    const auto out = firing_.fire(truth, from_wire(a->second), from_wire(d->second));
    // On disk before anyone can see the pulse: a restarted plant steps through it.
    if (journal_) journal_->append({to_journal_line({truth.seq, out})});
    const double k = plant_.config().coupling_scale;
    const std::optional<trace::PulseOutput> real =
        out ? std::optional(mission::scaled_by_coupling(*out, k)) : std::nullopt;
    last_truth_ = to_wire(truth, k, real ? &*real : nullptr, false, shell_.target_id());
    truth_out_.write(*last_truth_);
    plant_.step(out ? out->delta_L_N_kgm2_s : Vec3::Zero());
    aims_.erase(aims_.begin(), std::next(a));
    disturbances_.erase(disturbances_.begin(), std::next(d));
    measure();
  }
}

void PlantService::publish_end_truth() {
  if (end_truth_published_ || !have_twin_ || !last_twin_.end_of_run() || plant_.state().seq != last_twin_.seq()) return;
  truth_out_.write(to_wire(plant_.state(), plant_.config().coupling_scale, nullptr, true, shell_.target_id()));
  end_truth_published_ = true;
}

void PlantService::write_report() const {
  nlohmann::json j;
  j["plant_seq"] = plant_.state().seq;
  j["measurements_published"] = published_;
  j["outliers_injected"] = plant_.counters().outliers_injected;
  j["true_coupling_scale"] = plant_.config().coupling_scale;
  if (have_twin_) {
    const auto it = truth_.find(last_twin_.seq());
    j["twin_seq"] = last_twin_.seq();
    j["twin_coupling_scale"] = last_twin_.coupling_scale();
    if (it != truth_.end()) {
      const Vec3 w_twin(last_twin_.omega_BN_B_rad_s()[0], last_twin_.omega_BN_B_rad_s()[1],
                        last_twin_.omega_BN_B_rad_s()[2]);
      const Vec3 w_true = it->second.omega_BN_B_rad_s;
      j["rate_error_rel"] = (w_twin - w_true).norm() / w_true.norm();
      j["true_rate_rad_s"] = w_true.norm();
      j["twin_rate_rad_s"] = w_twin.norm();
    }
  }
  std::ofstream f(options_.report);
  f << j.dump(2) << "\n";
  if (!f) throw std::runtime_error("cannot write the report " + options_.report);
}

int PlantService::run() {
  if (!shell_.wait_until_ready([&] {
        return first_missing({shell_.missing_writers(aim_in_), shell_.missing_writers(disturbance_in_),
                              shell_.missing_writers(twin_in_), shell_.missing_readers(measurement_out_),
                              shell_.missing_readers(truth_out_)});
      })) {
    return 0;
  }
  if (!shell_.wait_for_start(counters_)) return 0;
  last_measurement_readers_ = measurement_out_.status().matched_readers;
  if (options_.journal.empty()) {
    measure();  // the state before pulse 0
  } else {
    resume_from_journal();
    publish_last_delivery();
  }
  while (!shell_.stopping()) {
    const uint64_t gen = shell_.wakeup().generation();
    shell_.poll_control();
    // A reader that matched late (a restarted twin) missed the volatile delivery it waits for.
    const int readers = measurement_out_.status().matched_readers;
    if (readers > last_measurement_readers_) publish_last_delivery();
    last_measurement_readers_ = readers;
    take_inputs();
    advance();
    publish_end_truth();
    shell_.beat(shell_.paused() ? despin::SERVICE_PAUSED : despin::SERVICE_RUNNING, counters_);
    if (have_twin_ && last_twin_.end_of_run() && plant_.state().seq >= last_twin_.seq() &&
        !options_.report.empty()) {
      write_report();
      options_.report.clear();  // once
    }
    shell_.wakeup().wait(gen, std::chrono::steady_clock::now() + std::chrono::milliseconds(50));
  }
  if (!options_.report.empty()) write_report();
  std::cerr << shell_.name() << ": " << published_ << " measurements published, plant at seq "
            << plant_.state().seq << ", " << plant_.counters().outliers_injected << " outliers injected"
            << std::endl;
  shell_.beat(despin::SERVICE_STOPPING, counters_, {}, true);
  // Within 5 s for both writers together (as the twin's stop: a dead supervisor never answers).
  const auto ack_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  measurement_out_.wait_for_acknowledgments(std::chrono::seconds(1));
  truth_out_.wait_for_acknowledgments_until(ack_deadline);  // the supervisor's records
  return 0;
}

}  // namespace despin::services
