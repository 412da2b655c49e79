// A ground participant's announcements (SPDP) where they are needed, not every 20 ms.
//
// Fast DDS 2.9 sends a new participant's first announcement before it listens, so Cyclone's
// immediate answer to it is lost, and Cyclone answers a known participant's later ones no more:
// the newcomer learns of the ground participant only from its next periodic announcement. Until
// session 10 that period was 20 ms, to every probed port, for the whole run: a third of the
// console's CPU (docs/dds.md, "Ground discovery"). Now the period is 1 s and this watches the
// DCPSParticipant built-in topic: each participant seen for the first time gets the ground
// participant's announcement again 20, 40, 80, 160, 320, 640 and 1 280 ms later (one
// announcement serves every participant due then). An announcement is made by setting the
// participant's USER_DATA to a new value (`dds_set_qos`), which Cyclone sends at once to every
// discovery address; peers see only the new user data ("despin announce N").
//
// A newcomer whose endpoints (DCPSPublication, DCPSSubscription) have arrived has heard us
// (a peer announces its endpoints to us only once it knows us), so its schedule ends there.
// Announcing more is not free: an announcement that reaches a peer which Cyclone has not yet
// processed makes that peer send its endpoints at once, Cyclone drops them (an unknown
// participant's), and the peer repeats them only at its next SEDP heartbeat, 1 s later in Fast
// DDS 2.9. With 7 announcements per newcomer while a run's five Fast DDS participants start
// together, that happened in about a quarter of light runs: the console did not know a
// service's writer, and the service's exit waited for the console's acknowledgements
// (docs/dds.md, "Ground discovery").
#pragma once

#include <dds/dds.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

namespace despin::ground {

// The periodic announcement period that create_participant() gives Cyclone.
inline constexpr std::chrono::milliseconds kSpdpPeriod{1000};
// After a participant is first seen, announce again this long after it (doubling).
inline constexpr std::chrono::milliseconds kFirstNudge{20};
inline constexpr int kNudges = 7;  // 20 .. 1 280 ms

class DiscoveryNudger {
 public:
  // Watches from now on; delete it before the participant. Throws on a DDS error.
  explicit DiscoveryNudger(dds_entity_t participant);
  ~DiscoveryNudger();
  DiscoveryNudger(const DiscoveryNudger&) = delete;
  DiscoveryNudger& operator=(const DiscoveryNudger&) = delete;

  std::uint64_t participants_seen() const { return seen_count_.load(); }  // other than our own
  // Newcomers whose schedule ended early because their endpoints arrived.
  std::uint64_t participants_answered() const { return answered_count_.load(); }
  std::uint64_t announcements() const { return announcements_.load(); }
  std::chrono::steady_clock::time_point last_announcement() const {
    return std::chrono::steady_clock::time_point(std::chrono::steady_clock::duration(last_announcement_.load()));
  }

 private:
  void run();
  void announce();

  dds_entity_t participant_, reader_ = 0, publications_ = 0, subscriptions_ = 0, waitset_ = 0, stop_ = 0;
  std::atomic<std::uint64_t> seen_count_{0}, answered_count_{0}, announcements_{0};
  std::atomic<std::chrono::steady_clock::rep> last_announcement_{0};
  std::thread thread_;
};

}  // namespace despin::ground
