// dds_echo_peer: the other process of test_dds's cross-process test. Takes PulseResult
// samples from topic IN and publishes each one unchanged on topic OUT, COUNT times, then
// waits until they are acknowledged. Loopback guard and domain as every despin program:
// FASTRTPS_DEFAULT_PROFILES_FILE and DESPIN_DOMAIN_ID from the environment.
// Exit codes: 0 done, 2 usage, 3 timeout, 4 error.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "dds/reader.hpp"
#include "dds/writer.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: dds_echo_peer IN_TOPIC OUT_TOPIC COUNT TIMEOUT_S\n");
    return 2;
  }
  try {
    using namespace std::chrono;
    const int count = std::atoi(argv[3]);
    const seconds timeout(std::atoi(argv[4]));
    despin::dds::ParticipantOptions options;
    options.name = "dds_echo_peer";
    despin::dds::Participant participant(options);
    despin::dds::Reader<despin::PulseResult> in(participant, argv[1]);
    despin::dds::Writer<despin::PulseResult> out(participant, argv[2]);
    if (!out.wait_for_readers(1, timeout)) {
      std::fprintf(stderr, "dds_echo_peer: no reader on %s\n", argv[2]);
      return 3;
    }
    for (int i = 0; i < count; ++i) {
      auto sample = in.take(timeout);
      if (!sample) {
        std::fprintf(stderr, "dds_echo_peer: no sample %d on %s\n", i, argv[1]);
        return 3;
      }
      out.write(*sample);
    }
    return out.wait_for_acknowledgments(timeout) ? 0 : 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_echo_peer: %s\n", e.what());
    return 4;
  }
}
