// A faulty or forging peer on a plain (insecure) domain for tests/integration/test_validation.sh:
// it takes the participant name of a real process (--as NAME, e.g. despin-optimiser), waits
// until the run is going (a TwinState with seq >= 3: every service has matched its real
// peers, so its writers are the second of that name), then answers every TwinState k with
//   AimCommand k with a NaN axis                    -> non_finite
//   AimCommand k + 1000                             -> unexpected_seq
//   AimCommand k for another target_id              -> wrong_target
//   AimCommand k + 1, well formed, pointing away    -> unexpected_writer (not the first writer)
//   PulseResult k with a NaN ΔL                     -> non_finite
//   PulseResult k + 1, well formed, ΔL_z = +1       -> unexpected_writer or unexpected_seq
//   RunControl RESUME (the run is not paused)       -> not_allowed
//   RunControl PAUSE                                -> unexpected_writer
//   validation_injector TARGET_ID SECONDS --as NAME
//   validation_injector TARGET_ID SECONDS --wait-running
//     (publishes nothing: exit 0 once a TwinState with seq >= 3 is seen, 1 after SECONDS)
// Prints {"states":N,"written":M}. Exit 0 whatever the outcome: the test judges the run.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <thread>

#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/writer.hpp"

int main(int argc, char** argv) {
  const bool wait_running = argc == 4 && std::strcmp(argv[3], "--wait-running") == 0;
  if (!wait_running && (argc != 5 || std::strcmp(argv[3], "--as") != 0)) {
    std::fprintf(stderr, "usage: validation_injector TARGET_ID SECONDS (--as NAME | --wait-running)\n");
    return 2;
  }
  const std::string target = argv[1];
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::atof(argv[2]));
  if (wait_running) {
    despin::dds::ParticipantOptions watcher;
    watcher.name = "despin-test-watcher";
    despin::dds::Participant participant(watcher);
    despin::dds::Reader<despin::TwinState> states(participant);
    while (std::chrono::steady_clock::now() < end) {
      auto s = states.take(std::chrono::milliseconds(50));
      if (s && s->target_id() == target && s->seq() >= 3) return 0;
    }
    return 1;
  }
  despin::dds::ParticipantOptions po;
  po.name = argv[4];
  despin::dds::Participant participant(po);
  despin::dds::Reader<despin::TwinState> states(participant);
  long seen = 0, written = 0;
  std::optional<despin::dds::Writer<despin::AimCommand>> aim;
  std::optional<despin::dds::Writer<despin::PulseResult>> pulse;
  std::optional<despin::dds::Writer<despin::RunControl>> control;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  unsigned long long control_seq = 5000;
  while (std::chrono::steady_clock::now() < end) {
    auto s = states.take(std::chrono::milliseconds(50));
    if (!s || s->target_id() != target || s->end_of_run()) continue;
    ++seen;
    if (!aim) {
      if (s->seq() < 3) continue;
      aim.emplace(participant);  // created only now: matched after the real writers
      pulse.emplace(participant);
      control.emplace(participant);
      std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let them match
    }
    const unsigned long long k = s->seq();
    const auto send_aim = [&](unsigned long long seq, const std::string& id, std::array<double, 3> dir) {
      despin::AimCommand c;
      c.seq(seq);
      c.t_s(s->t_s());
      c.target_id(id);
      c.aim_dir_N(dir);
      aim->write(c);
      ++written;
    };
    send_aim(k, target, {nan, 0.0, 1.0});
    send_aim(k + 1000, target, {0.0, 0.0, -1.0});
    send_aim(k, "intruder", {0.0, 0.0, -1.0});
    send_aim(k + 1, target, {0.0, 0.0, -1.0});
    despin::PulseResult r;
    r.seq(k);
    r.target_id(target);
    r.delta_L_N_kgm2_s({nan, 0.0, 0.0});
    pulse->write(r);
    r.seq(k + 1);
    r.delta_L_N_kgm2_s({0.0, 0.0, 1.0});
    pulse->write(r);
    despin::RunControl c;
    c.target_id(target);
    c.seq(++control_seq);
    c.command(despin::RUN_RESUME);
    control->write(c);
    c.seq(++control_seq);
    c.command(despin::RUN_PAUSE);
    control->write(c);
    written += 4;
  }
  std::printf("{\"states\":%ld,\"written\":%ld}\n", seen, written);
  return 0;
}
