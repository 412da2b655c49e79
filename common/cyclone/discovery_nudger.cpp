#include "discovery_nudger.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

namespace despin::ground {

namespace {
using Clock = std::chrono::steady_clock;

dds_entity_t made(dds_entity_t e, const char* what) {
  if (e < 0) throw std::runtime_error(std::string("DiscoveryNudger: ") + what + ": " + dds_strretcode(e));
  return e;
}

std::string key_of(const dds_guid_t& g) { return std::string(reinterpret_cast<const char*>(g.v), sizeof g.v); }

// A newcomer's schedule: it was first seen at `first`; its next announcement is number `next`.
struct Schedule {
  Clock::time_point first;
  int next = 0;
  Clock::time_point due() const { return first + kFirstNudge * (1 << next); }
};

// Takes every sample of a built-in reader, calling `each` with the valid ones.
template <class Sample, class F>
void take_all(dds_entity_t reader, F&& each) {
  void* samples[16] = {};
  dds_sample_info_t infos[16];
  for (dds_return_t got; (got = dds_take(reader, samples, infos, 16, 16)) > 0;) {
    for (dds_return_t i = 0; i < got; ++i)
      if (infos[i].valid_data) each(*static_cast<const Sample*>(samples[i]));
    dds_return_loan(reader, samples, got);
  }
}
}  // namespace

DiscoveryNudger::DiscoveryNudger(dds_entity_t participant) : participant_(participant) {
  reader_ = made(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr), "DCPSParticipant reader");
  publications_ = made(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr), "DCPSPublication reader");
  subscriptions_ = made(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr), "DCPSSubscription reader");
  waitset_ = made(dds_create_waitset(participant), "waitset");
  stop_ = made(dds_create_guardcondition(participant), "guard condition");
  for (const dds_entity_t r : {reader_, publications_, subscriptions_})
    made(dds_waitset_attach(waitset_, made(dds_create_readcondition(r, DDS_ANY_STATE), "read condition"), 0), "attach read condition");
  made(dds_waitset_attach(waitset_, stop_, 1), "attach guard condition");
  thread_ = std::thread([this] { run(); });
}

DiscoveryNudger::~DiscoveryNudger() {
  dds_set_guardcondition(stop_, true);
  if (thread_.joinable()) thread_.join();
  dds_delete(waitset_);
  dds_delete(stop_);
  for (const dds_entity_t r : {reader_, publications_, subscriptions_}) dds_delete(r);  // their read conditions with them
}

void DiscoveryNudger::announce() {
  const std::string value = "despin announce " + std::to_string(announcements_.load() + 1);
  dds_qos_t* q = dds_create_qos();
  dds_qset_userdata(q, value.data(), value.size());
  const dds_return_t rc = dds_set_qos(participant_, q);
  dds_delete_qos(q);
  if (rc != DDS_RETCODE_OK) return;
  last_announcement_ = Clock::now().time_since_epoch().count();
  ++announcements_;
}

void DiscoveryNudger::run() {
  dds_guid_t own;
  std::set<std::string> seen, answered;  // participants seen; those whose endpoints arrived
  if (dds_get_guid(participant_, &own) == DDS_RETCODE_OK) seen.insert(key_of(own));
  std::map<std::string, Schedule> pending;  // newcomers not answered yet
  for (;;) {
    const auto now = Clock::now();
    Clock::time_point next = Clock::time_point::max();
    for (const auto& [key, s] : pending) next = std::min(next, s.due());
    const dds_duration_t timeout =
        pending.empty() ? DDS_SECS(1)
                        : std::max<dds_duration_t>(0, std::chrono::duration_cast<std::chrono::nanoseconds>(next - now).count());
    dds_attach_t triggered[4];
    const dds_return_t n = dds_waitset_wait(waitset_, triggered, 4, timeout);
    if (n < 0) return;  // the participant is gone
    bool stop = false;
    dds_read_guardcondition(stop_, &stop);
    if (stop) return;
    take_all<dds_builtintopic_participant_t>(reader_, [&](const dds_builtintopic_participant_t& p) {
      const std::string key = key_of(p.key);
      if (!seen.insert(key).second) return;
      ++seen_count_;
      if (!answered.count(key)) pending[key] = Schedule{Clock::now()};
    });
    const auto heard_us = [&](const dds_builtintopic_endpoint_t& e) {
      // A built-in topic's reader is never announced; one shows here only for a participant
      // of this process (which needs no announcement, but a test's newcomer is one).
      if (e.topic_name && std::string_view(e.topic_name).substr(0, 4) == "DCPS") return;
      const std::string key = key_of(e.participant_key);
      if (!answered.insert(key).second) return;
      if (pending.erase(key) > 0) ++answered_count_;
    };
    take_all<dds_builtintopic_endpoint_t>(publications_, heard_us);
    take_all<dds_builtintopic_endpoint_t>(subscriptions_, heard_us);
    // One announcement serves every newcomer due now or within the next few ms.
    const auto t = Clock::now();
    bool due = false;
    for (const auto& [key, s] : pending) due = due || s.due() <= t;
    if (!due) continue;
    announce();
    for (auto it = pending.begin(); it != pending.end();) {
      while (it->second.next < kNudges && it->second.due() <= t + kFirstNudge / 4) ++it->second.next;
      it = it->second.next >= kNudges ? pending.erase(it) : std::next(it);
    }
  }
}

}  // namespace despin::ground
