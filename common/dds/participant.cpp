#include "dds/participant.hpp"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <mutex>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "dds/interface_ready.hpp"
#include "dds/test_loss.hpp"
#include "security/identity_files.hpp"

namespace despin::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// Profiles are process-wide in Fast DDS (one XMLProfileManager, first definition of a
// name wins). despin loads exactly one profile file per process, so that a profile name
// can never silently resolve to another file's definition.
std::mutex g_profiles_mutex;
std::string g_loaded_file;

fdds::DomainParticipantQos load_participant_qos(const ProfileFile& file,
                                                const std::string& participant_profile) {
  std::lock_guard<std::mutex> lock(g_profiles_mutex);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  const auto lookup = [&] {
    return factory->get_participant_qos_from_profile(participant_profile, qos) ==
           ReturnCode_t::RETCODE_OK;
  };
  if (!g_loaded_file.empty()) {
    if (g_loaded_file != file.path) {
      throw DdsError("DDS profile file '" + file.path + "' (from " + file.origin +
                     ") requested, but this process already loaded '" + g_loaded_file +
                     "': one profile file per process");
    }
  } else {
    // Fast DDS reads FASTRTPS_DEFAULT_PROFILES_FILE by itself the first time profiles are
    // needed: point it at the chosen file so that it is the only file read, and read it.
    ::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", file.path.c_str(), 1);
    factory->load_profiles();
    bool parsed = true;
    if (!lookup()) {
      // Fast DDS had loaded its defaults before us (a participant created elsewhere).
      parsed = factory->load_XML_profiles_file(file.path) == ReturnCode_t::RETCODE_OK;
    }
    if (!parsed) {
      throw DdsError("DDS profile file '" + file.path + "' (from " + file.origin +
                     "): Fast DDS cannot parse it (see the Fast DDS log above)");
    }
    g_loaded_file = file.path;
  }
  if (!lookup()) {
    throw DdsError("DDS profile file '" + file.path + "' (from " + file.origin +
                   ") has no participant profile '" + participant_profile + "'");
  }
  return qos;
}

// The builtin DDS Security plugins with the process's files (checked first, so that a bad
// certificate is one clear message rather than a failed create_participant).
void add_security(fdds::DomainParticipantQos& qos, const ParticipantOptions& o) {
  const std::string who = o.security_identity.empty() ? o.name : o.security_identity;
  const security::IdentityFiles f = security::identity_files(o.security_dir, who);
  security::check_identity(f);
  auto& props = qos.properties().properties();
  const auto set = [&](const std::string& name, const std::string& value) { props.emplace_back(name, value); };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", "file://" + f.ca);
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", "file://" + f.certificate);
  set("dds.sec.auth.builtin.PKI-DH.private_key", "file://" + f.private_key);
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", "file://" + f.ca);
  set("dds.sec.access.builtin.Access-Permissions.governance", "file://" + f.governance);
  set("dds.sec.access.builtin.Access-Permissions.permissions", "file://" + f.permissions);
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace

namespace detail {

struct ParticipantCore::Topics {
  std::mutex mutex;
  std::map<std::string, fdds::Topic*, std::less<>> by_name;
};

ParticipantCore::ParticipantCore(const ParticipantOptions& options)
    : topics_(std::make_unique<Topics>()) {
  profile = resolve_profile_file(options.profile_file);
  domain_id = options.domain_id >= 0 ? options.domain_id : domain_id_from_env();
  if (domain_id > 232) {
    throw std::invalid_argument("ParticipantOptions.domain_id=" + std::to_string(domain_id) +
                                ": expected 0..232");
  }
  fdds::DomainParticipantQos qos = load_participant_qos(profile, options.participant_profile);
  if (!options.allow_non_loopback) check_loopback_only(qos, options.participant_profile);
  // Fast DDS takes the interfaces it binds to once, now: the profile's must be running.
  const std::string who = options.name.empty() ? "despin" : options.name;
  if (const auto waited = wait_for_interfaces(qos, who, options.participant_profile + "' of '" + profile.path,
                                              options.interface_timeout);
      waited.count() > 0) {
    std::string names;
    for (const auto& e : whitelist_entries(qos)) names += (names.empty() ? "" : ", ") + e;
    std::cerr << who << ": waited " << waited.count() << " ms for the DDS interface " << names
              << " to be running before creating the participant (docs/hil.md)" << std::endl;
  }
  if (const int drop = test_drop_percent(); drop > 0) {
    if (!options.allow_non_loopback)
      throw LoopbackGuardError("DESPIN_TEST_DROP_PERCENT: the lossy test transport listens on every interface; "
                               "only on the namespaced test hosts (despin run --hosts, docs/hil.md)");
    use_lossy_transport(qos, drop);
  }
  if (!options.name.empty()) qos.name(options.name);
  if (!options.security_dir.empty()) add_security(qos, options);

  auto* factory = fdds::DomainParticipantFactory::get_instance();
  // The listener only hears discovery (names of peers); every status goes to the entities'
  // own listeners (StatusMask::none()).
  participant = factory->create_participant(static_cast<fdds::DomainId_t>(domain_id), qos, peers.listener(),
                                            fdds::StatusMask::none());
  if (participant == nullptr) {
    throw DdsError("create_participant failed on domain " + std::to_string(domain_id) +
                   " with profile '" + options.participant_profile + "' of " + profile.path +
                   (options.security_dir.empty() ? std::string()
                                                 : " and DDS Security from " + options.security_dir +
                                                       " (see the Fast DDS log above)"));
  }
  {
    GuidPrefix own{};
    std::memcpy(own.data(), participant->guid().guidPrefix.value, own.size());
    peers.set(own, qos.name().to_string());
  }
  publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher == nullptr || subscriber == nullptr) {
    participant->delete_contained_entities();
    factory->delete_participant(participant);
    throw DdsError("create_publisher/create_subscriber failed on domain " +
                   std::to_string(domain_id));
  }
}

ParticipantCore::~ParticipantCore() {
  // Writers and readers are gone (each held this core). Then topics, publisher,
  // subscriber; delete_contained_entities releases all three, the factory the participant.
  participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
}

fdds::Topic* ParticipantCore::topic(std::string_view name, const TypeFactory& make_type) {
  std::lock_guard<std::mutex> lock(topics_->mutex);
  fdds::TypeSupport type(make_type());
  const std::string type_name = type.get_type_name();
  if (auto it = topics_->by_name.find(name); it != topics_->by_name.end()) {
    if (it->second->get_type_name() != type_name) {
      throw DdsError("topic '" + std::string(name) + "' exists with type " +
                     it->second->get_type_name() + ", requested with type " + type_name);
    }
    return it->second;
  }
  if (participant->find_type(type_name).empty() &&
      type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("register_type failed for " + type_name);
  }
  fdds::Topic* t = participant->create_topic(std::string(name), type_name, fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) {
    throw DdsError("create_topic failed for '" + std::string(name) + "' (" + type_name + ")");
  }
  topics_->by_name.emplace(std::string(name), t);
  return t;
}

}  // namespace detail

Participant::Participant(const ParticipantOptions& options)
    : core_(std::make_shared<detail::ParticipantCore>(options)) {}

Participant::~Participant() = default;

int Participant::domain_id() const { return core_->domain_id; }
const ProfileFile& Participant::profile_file() const { return core_->profile; }
fdds::DomainParticipant& Participant::native() const { return *core_->participant; }

}  // namespace despin::dds
