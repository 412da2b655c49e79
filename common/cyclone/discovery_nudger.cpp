#include "discovery_nudger.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace despin::ground {

namespace {
using Clock = std::chrono::steady_clock;

dds_entity_t made(dds_entity_t e, const char* what) {
  if (e < 0) throw std::runtime_error(std::string("DiscoveryNudger: ") + what + ": " + dds_strretcode(e));
  return e;
}

std::string key_of(const dds_guid_t& g) { return std::string(reinterpret_cast<const char*>(g.v), sizeof g.v); }
}  // namespace

DiscoveryNudger::DiscoveryNudger(dds_entity_t participant) : participant_(participant) {
  reader_ = made(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr), "DCPSParticipant reader");
  waitset_ = made(dds_create_waitset(participant), "waitset");
  stop_ = made(dds_create_guardcondition(participant), "guard condition");
  const dds_entity_t data = made(dds_create_readcondition(reader_, DDS_ANY_STATE), "read condition");
  made(dds_waitset_attach(waitset_, data, 0), "attach read condition");
  made(dds_waitset_attach(waitset_, stop_, 1), "attach guard condition");
  thread_ = std::thread([this] { run(); });
}

DiscoveryNudger::~DiscoveryNudger() {
  dds_set_guardcondition(stop_, true);
  if (thread_.joinable()) thread_.join();
  dds_delete(waitset_);
  dds_delete(stop_);
  dds_delete(reader_);  // its read condition with it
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
  std::set<std::string> seen;
  if (dds_get_guid(participant_, &own) == DDS_RETCODE_OK) seen.insert(key_of(own));
  std::vector<Clock::time_point> due;  // ascending
  for (;;) {
    const auto now = Clock::now();
    const dds_duration_t timeout =
        due.empty() ? DDS_SECS(1)
                    : std::max<dds_duration_t>(0, std::chrono::duration_cast<std::chrono::nanoseconds>(due.front() - now).count());
    dds_attach_t triggered[2];
    const dds_return_t n = dds_waitset_wait(waitset_, triggered, 2, timeout);
    if (n < 0) return;  // the participant is gone
    bool stop = false;
    dds_read_guardcondition(stop_, &stop);
    if (stop) return;
    void* samples[16] = {};
    dds_sample_info_t infos[16];
    for (dds_return_t got; (got = dds_take(reader_, samples, infos, 16, 16)) > 0;) {
      for (dds_return_t i = 0; i < got; ++i) {
        if (!infos[i].valid_data) continue;
        const auto* p = static_cast<const dds_builtintopic_participant_t*>(samples[i]);
        if (!seen.insert(key_of(p->key)).second) continue;
        ++seen_count_;
        const auto first = Clock::now();
        for (int k = 0; k < kNudges; ++k) due.push_back(first + kFirstNudge * (1 << k));
      }
      dds_return_loan(reader_, samples, got);
    }
    std::sort(due.begin(), due.end());
    const auto t = Clock::now();
    if (!due.empty() && due.front() <= t) {
      announce();  // and for whoever is due within the next few ms: one announcement serves them all
      due.erase(due.begin(), std::upper_bound(due.begin(), due.end(), t + kFirstNudge / 4));
    }
  }
}

}  // namespace despin::ground
