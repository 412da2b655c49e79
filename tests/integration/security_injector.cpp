// An attacker on the loopback domain for tests/integration/test_security.sh: publishes
// AimCommands pointing away from the target, PulseResults with a large ΔL and a RunControl
// STOP for one target during a run, as fast as it can.
//   security_injector TARGET_ID SECONDS [--security-dir DIR --identity PROCESS]
//   security_injector --listen N SECONDS --security-dir DIR --identity PROCESS
//     (the Cyclone -> Fast DDS direction: counts RotationMeasurements, e.g. from a secure
//     despin-replay, until N or SECONDS; prints {"received":K})
// Without --security-dir it has no credentials; with one it authenticates as PROCESS (whose
// permissions may refuse it the writers). Prints one JSON line: per topic whether its writer
// was created ("refused" holds the reason otherwise), samples written, the most readers
// matched at any time. Exit 0 whatever the outcome: the test judges it.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <thread>

#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/writer.hpp"

namespace {

struct Attempt {
  std::string refused;  // "" when the writer exists
  long written = 0;
  int max_matched = 0;
};

template <class T>
std::optional<despin::dds::Writer<T>> make_writer(despin::dds::Participant& p, Attempt& a) {
  try {
    return std::optional<despin::dds::Writer<T>>(std::in_place, p);
  } catch (const std::exception& e) {
    a.refused = e.what();
    for (char& c : a.refused)
      if (c == '"' || c == '\\' || c == '\n') c = ' ';
    return std::nullopt;
  }
}

std::string json(const char* name, const Attempt& a) {
  return std::string("\"") + name + "\":{\"refused\":\"" + a.refused + "\",\"written\":" + std::to_string(a.written) +
         ",\"max_matched\":" + std::to_string(a.max_matched) + "}";
}

int listen(int argc, char** argv) {
  if (argc != 8) {
    std::fprintf(stderr, "usage: security_injector --listen N SECONDS --security-dir DIR --identity PROCESS\n");
    return 2;
  }
  despin::dds::ParticipantOptions po;
  po.name = "despin-listener";
  po.security_dir = argv[5];
  po.security_identity = argv[7];
  despin::dds::Participant participant(po);
  despin::dds::Reader<despin::RotationMeasurement> in(participant);
  const long want = std::atol(argv[2]);
  long received = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::atof(argv[3]));
  while (received < want && std::chrono::steady_clock::now() < end) {
    received += static_cast<long>(in.take_all().size());
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::printf("{\"received\":%ld}\n", received);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--listen") == 0) return listen(argc, argv);
  if (argc != 3 && argc != 7) {
    std::fprintf(stderr, "usage: security_injector TARGET_ID SECONDS [--security-dir DIR --identity PROCESS]\n");
    return 2;
  }
  const std::string target = argv[1];
  const double seconds = std::atof(argv[2]);
  despin::dds::ParticipantOptions po;
  po.name = "despin-injector";
  if (argc == 7) {
    po.security_dir = argv[4];
    po.security_identity = argv[6];
  }
  despin::dds::Participant participant(po);
  Attempt aim, pulse, control;
  auto aim_w = make_writer<despin::AimCommand>(participant, aim);
  auto pulse_w = make_writer<despin::PulseResult>(participant, pulse);
  auto control_w = make_writer<despin::RunControl>(participant, control);

  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (unsigned long long seq = 0; std::chrono::steady_clock::now() < end; seq = (seq + 1) % 400) {
    if (aim_w) {
      despin::AimCommand c;
      c.seq(seq);
      c.target_id(target);
      c.hold_fire(false);
      c.aim_dir_N({0.0, 0.0, -1.0});  // away from the target
      aim_w->write(c);
      ++aim.written;
      aim.max_matched = std::max(aim.max_matched, aim_w->status().matched_readers);
    }
    if (pulse_w) {
      despin::PulseResult r;
      r.seq(seq);
      r.target_id(target);
      r.delta_L_N_kgm2_s({0.0, 0.0, 1.0});
      pulse_w->write(r);
      ++pulse.written;
      pulse.max_matched = std::max(pulse.max_matched, pulse_w->status().matched_readers);
    }
    if (control_w && seq % 50 == 0) {
      despin::RunControl s;
      s.seq(1000 + seq);
      s.target_id(target);
      s.command(despin::RUN_STOP);
      control_w->write(s);
      ++control.written;
      control.max_matched = std::max(control.max_matched, control_w->status().matched_readers);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::printf("{%s,%s,%s}\n", json("AimCommand", aim).c_str(), json("PulseResult", pulse).c_str(),
              json("RunControl", control).c_str());
  return 0;
}
