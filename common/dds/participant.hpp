// Participant: one DomainParticipant per process with its Publisher and Subscriber, the
// topics it has created, and the loopback guard in front of it (dds/loopback_guard.hpp).
//
// Ownership: Participant, Writer<T> and Reader<T> share one detail::ParticipantCore. The
// core is released with its last owner, so entities are always deleted in reverse order of
// creation (data writers/readers by their Writer/Reader, then topics, publisher, subscriber,
// participant by the core) whatever order the C++ objects go out of scope in.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "dds/loopback_guard.hpp"
#include "dds/peer_names.hpp"
#include "dds/safe_type.hpp"
#include "dds/topics.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class Publisher;
class Subscriber;
class Topic;
class TopicDataType;
}  // namespace eprosima::fastdds::dds

namespace despin::dds {

// Any Fast DDS call that fails: one message naming the call, the entity and the profile.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ParticipantOptions {
  std::string profile_file;       // --dds-profile; empty: FASTRTPS_DEFAULT_PROFILES_FILE, default
  std::string participant_profile = std::string(profile::kParticipant);
  int domain_id = -1;             // < 0: DESPIN_DOMAIN_ID (0 when unset)
  std::string name;               // participant name shown in discovery, e.g. "despin-twin"
  bool allow_non_loopback = false;  // only for deploy/dds/fastdds-lan.xml (an explicit flag)
  // --security-dir: a deploy/security/make-pki.sh directory; the participant then uses DDS
  // Security (PKI-DH, Access-Permissions, AES-GCM-GMAC) with the identity of
  // `security_identity` (a topology process; empty: `name`). Empty: no security.
  std::string security_dir;
  std::string security_identity;
  // How long to wait for the profile's interfaces to be RUNNING before creating the
  // participant (dds/interface_ready.hpp); then DdsError.
  std::chrono::milliseconds interface_timeout{10000};
};

namespace detail {
class ParticipantCore;
}

class Participant {
 public:
  // Resolves and loads the profile file, checks it (loopback guard), creates the
  // participant, its publisher and subscriber. Throws LoopbackGuardError, DdsError.
  explicit Participant(const ParticipantOptions& options = {});
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  int domain_id() const;
  const ProfileFile& profile_file() const;
  eprosima::fastdds::dds::DomainParticipant& native() const;

  // The topic `name` of type T: registered and created on first use, then shared.
  template <class T>
  eprosima::fastdds::dds::Topic* topic(std::string_view name);

  const std::shared_ptr<detail::ParticipantCore>& core() const { return core_; }

 private:
  std::shared_ptr<detail::ParticipantCore> core_;
};

namespace detail {

using TypeFactory = std::function<eprosima::fastdds::dds::TopicDataType*()>;

class ParticipantCore {
 public:
  explicit ParticipantCore(const ParticipantOptions& options);
  ~ParticipantCore();  // deletes topics, publisher, subscriber, participant (in that order)
  ParticipantCore(const ParticipantCore&) = delete;
  ParticipantCore& operator=(const ParticipantCore&) = delete;

  eprosima::fastdds::dds::Topic* topic(std::string_view name, const TypeFactory& make_type);

  int domain_id = 0;
  ProfileFile profile;
  eprosima::fastdds::dds::DomainParticipant* participant = nullptr;
  eprosima::fastdds::dds::Publisher* publisher = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber = nullptr;
  // Every discovered participant's name (and this one's), for the readers' writer filter.
  // Declared before the participant is created with its listener, released after it.
  PeerNames peers;

 private:
  struct Topics;
  std::unique_ptr<Topics> topics_;
};

}  // namespace detail

template <class T>
eprosima::fastdds::dds::Topic* Participant::topic(std::string_view name) {
  // SafeType: a peer's undecodable sample is dropped and counted, never thrown into take().
  return core_->topic(name, [] { return new SafeType<typename TopicTraits<T>::PubSubType>(); });
}

}  // namespace despin::dds
