#include "cyclone/cyclone_topics.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "despin.h"   // idlc output (despin_idl_cyclone)
#include "cyclone/cyclone_security.hpp"
#include "cyclone/discovery_nudger.hpp"
#include "paths/share_dir.hpp"
#include "topology/topology.hpp"

namespace despin::ground {

namespace {
// The idlc type descriptor of each IDL type (the C binding: the one thing the topology cannot
// name). A topology topic without a descriptor here is refused at start.
const dds_topic_descriptor_t* descriptor_of(std::string_view type) {
  static const std::pair<std::string_view, const dds_topic_descriptor_t*> kDescriptors[] = {
      {"TwinState", &despin_TwinState_desc},
      {"PointingDisturbance", &despin_PointingDisturbance_desc},
      {"AimCommand", &despin_AimCommand_desc},
      {"PulseResult", &despin_PulseResult_desc},
      {"PlantTruth", &despin_PlantTruth_desc},
      {"MissionForecast", &despin_MissionForecast_desc},
      {"MeritMap", &despin_MeritMap_desc},
      {"RotationMeasurement", &despin_RotationMeasurement_desc},
      {"ServiceStatus", &despin_ServiceStatus_desc},
      {"ScenarioAnnouncement", &despin_ScenarioAnnouncement_desc},
      {"RunControl", &despin_RunControl_desc},
      {"OperatorAction", &despin_OperatorAction_desc},
      {"Alarm", &despin_Alarm_desc},
  };
  for (const auto& [t, d] : kDescriptors)
    if (t == type) return d;
  throw std::logic_error("despin-ground: topology type " + std::string(type) + " has no Cyclone descriptor");
}
}  // namespace

const std::vector<CycloneTopic>& cyclone_topics() {
  static const std::vector<CycloneTopic> topics = [] {
    std::vector<CycloneTopic> out;
    for (const auto& t : topology::despin_topology().topic())
      out.push_back({t.type(), t.name(), t.profile(), descriptor_of(t.type())});
    return out;
  }();
  return topics;
}

const CycloneTopic& cyclone_topic(std::string_view topic) {
  std::string known;
  for (const auto& t : cyclone_topics()) {
    if (t.topic == topic) return t;
    known += (known.empty() ? "" : ", ") + std::string(t.topic);
  }
  throw std::invalid_argument("topic \"" + std::string(topic) + "\" is not a despin topic (allowed: " + known + ")");
}

std::vector<const CycloneTopic*> select_topics(const std::string& list) {
  std::vector<const CycloneTopic*> out;
  if (list.empty()) {
    for (const auto& t : cyclone_topics()) out.push_back(&t);
    return out;
  }
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t comma = list.find(',', start);
    if (comma == std::string::npos) comma = list.size();
    const std::string name = list.substr(start, comma - start);
    if (!name.empty()) {
      const CycloneTopic* t = &cyclone_topic(name);
      bool dup = false;
      for (auto* x : out) dup |= x == t;
      if (!dup) out.push_back(t);
    }
    start = comma + 1;
  }
  if (out.empty()) throw std::invalid_argument("--topics \"" + list + "\" names no topic");
  return out;
}

namespace {
// Topics whose writers keep only the last sample per instance (deploy/dds: despin_latched,
// despin_command, despin_health): the state of the run rather than a stream.
bool latched(const CycloneTopic& t) {
  return t.profile == "despin_latched" || t.profile == "despin_command" || t.profile == "despin_health";
}
}  // namespace

dds_qos_t* reader_qos(const CycloneTopic&) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 4096);
  dds_qset_resource_limits(q, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  // Transient-local on every topic: the onboard writers are transient-local (deploy/dds), so
  // a sample written before this side had matched the writer still comes from its history
  // (Fast DDS starts sending as soon as it has seen this reader; Cyclone drops data from a
  // writer it has not matched yet, and a volatile reader would never ask for it again).
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  return q;
}

dds_qos_t* writer_qos(const CycloneTopic& t) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  // Transient-local like the onboard writers (deploy/dds): a recorder on the other end
  // requests transient-local on every topic; volatile onboard readers get no history.
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST,
                   latched(t) ? 1 : t.profile == "despin_bulk" ? 2 : t.profile == "despin_log" ? 1024 : 64);
  // Fast DDS readers of despin_pulse_cycle and despin_health request a 1 s automatic
  // liveliness lease and (health) a 1 s deadline: offer no less.
  dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(1));
  if (t.profile == "despin_health") dds_qset_deadline(q, DDS_SECS(1));
  return q;
}

int domain_id_from_env() {
  const char* s = std::getenv("DESPIN_DOMAIN_ID");
  if (!s || !*s) return 0;
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  if (*end || v < 0 || v > 232)
    throw std::invalid_argument(std::string("DESPIN_DOMAIN_ID \"") + s + "\": allowed range 0..232");
  return static_cast<int>(v);
}

int participant_index_max_from_env() {
  const char* s = std::getenv(kParticipantIndexMaxEnv);
  if (!s || !*s) return -1;
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  if (*end || v < 0 || v > kParticipantIndexMaxLimit)
    throw std::invalid_argument(std::string(kParticipantIndexMaxEnv) + " \"" + s + "\": allowed range 0.." +
                                std::to_string(kParticipantIndexMaxLimit));
  return static_cast<int>(v);
}

dds_return_t check(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error(what + ": " + dds_strretcode(rc));
  return rc;
}

dds_entity_t create_participant(const std::string& security_dir, const std::string& process) {
  if (!std::getenv("CYCLONEDDS_URI")) {
    const std::string def = paths::share_file("dds/cyclonedds-loopback.xml");
    if (def.empty())
      throw std::runtime_error("CYCLONEDDS_URI is not set and no default profile was found (share/despin/dds/"
                               "cyclonedds-loopback.xml beside the binary, or DESPIN_SHARE_DIR)");
    ::setenv("CYCLONEDDS_URI", ("file://" + def).c_str(), 1);
  }
  // Periodic participant announcements every 1 s (Cyclone's default 30 s; 20 ms until session
  // 10), and where a newcomer needs them, right after it appears: the DiscoveryNudger of each
  // ground process (discovery_nudger.hpp: why). First in the list: a CYCLONEDDS_URI file that
  // sets SPDPInterval itself wins.
  static const std::string spdp_setting = "<Discovery><SPDPInterval>" + std::to_string(kSpdpPeriod.count()) +
                                          " ms</SPDPInterval></Discovery>,";
  if (const std::string uri = std::getenv("CYCLONEDDS_URI"); uri.rfind(spdp_setting, 0) != 0)
    ::setenv("CYCLONEDDS_URI", (spdp_setting + uri).c_str(), 1);
  // The participant indices to probe (docs/dds.md, "Ground discovery"): the supervisor sets
  // DESPIN_PARTICIPANT_INDEX_MAX from the run's size; appended, so it wins over the profile's 30.
  if (const int max_index = participant_index_max_from_env(); max_index >= 0) {
    const std::string bound = ",<Discovery><MaxAutoParticipantIndex>" + std::to_string(max_index) +
                              "</MaxAutoParticipantIndex></Discovery>";
    if (const std::string uri = std::getenv("CYCLONEDDS_URI");
        uri.size() < bound.size() || uri.compare(uri.size() - bound.size(), bound.size(), bound) != 0)
      ::setenv("CYCLONEDDS_URI", (uri + bound).c_str(), 1);
  }
  if (!security_dir.empty()) enable_security(security_dir, process);
  const int domain = domain_id_from_env();
  // The participant's name in discovery is its topology process: the onboard services accept
  // a topic only from the participants the topology names as its publishers.
  dds_qos_t* q = dds_create_qos();
  if (!process.empty()) dds_qset_entity_name(q, process.c_str());
  const dds_entity_t p = dds_create_participant(static_cast<dds_domainid_t>(domain), q, nullptr);
  dds_delete_qos(q);
  return check(p, "dds_create_participant (domain " + std::to_string(domain) + ", CYCLONEDDS_URI " +
                      std::getenv("CYCLONEDDS_URI") + ")");
}

}  // namespace despin::ground
