// despin-twin adapter: TwinCore over DDS (docs/architecture.md, pulse-cycle steps 1 and 5).
#pragma once

#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "mission/cores/core_configs.hpp"
#include "mission/cores/mission_forecaster.hpp"
#include "mission/cores/target_model.hpp"
#include "mission/cores/twin_core.hpp"
#include "mission/estimation/twin_estimator.hpp"
#include "kit/service_shell.hpp"
#include "kit/state_journal.hpp"
#include "twin_checkpoint.hpp"
#include "slot_misses.hpp"
#include "twin_journal.hpp"

namespace despin::services {

struct TwinOptions {
  double peer_timeout_s = 3.0;  // heartbeat age after which a peer counts as vanished
  double resend_after_s = 2.0;  // lockstep: republish TwinState k when PulseResult k is this late
  std::string checkpoint_path;  // last applied state, resumed from after a restart ("" = none)
  double forecast_interval_s = 10.0;  // mission seconds between MissionForecasts (and after accepted measurements)
};

class TwinService {
  dds::Writer<despin::TwinState> state_out_;       // TwinState k: the state just before pulse k
  dds::Writer<despin::MissionForecast> forecast_out_;  // low rate and after accepted measurements
  dds::Reader<despin::PulseResult> pulse_in_;      // PulseResult k from the tracer: the ΔL to apply
  dds::Reader<despin::ServiceStatus> peers_in_;    // peers' heartbeats: a vanished service is reported
  // Resync (scenario resync.policy != none, docs/resync.md): measured rotation states (despin-plant,
  // a measurement file) correct the twin through its estimator. Absent otherwise.
  std::optional<dds::Reader<despin::RotationMeasurement>> measurements_in_;

 public:
  static constexpr const char* kName = "despin-twin";
  static const char* const kHelp;  // --help text: what the process does
  using Options = TwinOptions;
  static void add_flags(CLI::App& app, Options& options);

  TwinService(dds::Participant& participant, ServiceShell& shell,
              const scenario::LoadedScenario& scn, TwinOptions options);
  int run();  // until RunControl STOP or a signal; 0 on a clean stop

 private:
  enum class Pacing { kLockstep, kRealtime };
  void publish_state(bool repeat);
  void apply(const despin::PulseResult* result);  // nullptr: missed / held, zero ΔL
  // Closed loop (twin_closed_loop.cpp). A lockstep twin beside despin-plant publishes TwinState
  // k only once the plant's delivery marker of pulse k's instant is here, with exactly that
  // delivery as one estimator batch (as the in-process loop): the run is bit-identical.
  // TwinState k (k = the current seq), if it may be published now: true when it was.
  bool publish_next_state();
  void resume_from_journal();  // --checkpoint of a closed-loop run: replay what the dead twin applied
  void journal_applied(const despin::PulseResult* result);
  void housekeeping();
  void check_peers();
  mission::TwinState current() const;  // the twin core's state, or the estimator's
  void take_measurements();
  despin::ServiceState service_state() const;
  void resume_from_checkpoint();  // --checkpoint of this run: continue where the last twin stopped
  void write_checkpoint() const;
  void publish_forecast(const mission::TwinState& s);  // when due (forecast_interval_s, accepted measurements)

  ServiceShell& shell_;
  TwinOptions options_;
  mission::TargetModel model_;
  mission::TwinCore core_;
  std::optional<mission::TwinEstimator> estimator_;  // resync policy != none
  mission::StopRule stop_;
  mission::MissionForecaster forecaster_;
  double last_forecast_t_s_ = -1.0;
  uint64_t forecast_accepted_ = 0;  // estimator's accepted measurements at the last forecast
  std::string scenario_hash_;
  Pacing pacing_ = Pacing::kLockstep;
  double period_s_ = 0.02;  // wall-clock pulse period (1 / (f_rep · scale)) in realtime
  ServiceCounters counters_;
  uint64_t pulses_applied_ = 0;
  bool end_of_run_ = false;
  int last_state_readers_ = 0;
  int last_alive_tracers_ = 0;
  struct Peer {
    std::chrono::steady_clock::time_point last_beat;
    bool vanished = false;
  };
  std::map<std::string, Peer> peers_;
  int vanished_ = 0;
  std::vector<std::string> peer_names_;  // the services whose heartbeats are watched (topology)
  uint32_t measurements_since_state_ = 0, last_measurements_ = 0;
  std::chrono::steady_clock::time_point last_publish_{};
  std::chrono::steady_clock::time_point last_peer_check_{};  // a long gap: the twin itself stalled
  despin::TwinState last_state_;  // the last TwinState published (a repeat writes it again)
  bool gated_ = false;
  bool state_pending_ = false;    // gated: the state after the last pulse waits for the delivery
  std::optional<uint64_t> delivered_through_;  // the plant's last delivery marker
  std::vector<mission::RotationMeasurement> batch_;  // gated: the delivery not yet applied
  // Measurements already taken, (t_s, source, seq): a plant that republishes its last delivery
  // (a reader matched late, it was restarted) is not applied twice. Older than the estimator's
  // history are forgotten (they are too old to apply anyway).
  std::set<std::tuple<double, std::string, uint64_t>> seen_;
  std::optional<StateJournal> journal_;  // closed loop + --checkpoint
  bool replaying_ = false;               // the journal's entries: nothing is written
  SlotMisses slot_misses_{0.02};         // real time: why each slot was missed
};

}  // namespace despin::services
