#include "dds/peer_names.hpp"

#include <cstring>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

namespace despin::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;

namespace {
GuidPrefix to_prefix(const eprosima::fastrtps::rtps::GuidPrefix_t& p) {
  GuidPrefix out{};
  std::memcpy(out.data(), p.value, out.size());
  return out;
}
}  // namespace

struct PeerNames::Listener : fdds::DomainParticipantListener {
  explicit Listener(PeerNames& owner) : names(owner) {}
  void on_participant_discovery(fdds::DomainParticipant*, ParticipantDiscoveryInfo&& info) override {
    const GuidPrefix prefix = to_prefix(info.info.m_guid.guidPrefix);
    switch (info.status) {
      case ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
      case ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT:
        names.set(prefix, info.info.m_participantName.to_string());
        break;
      default:  // removed or dropped: its name is kept, its last samples may still be in a reader
        break;
    }
  }
  PeerNames& names;
};

PeerNames::PeerNames() : listener_(std::make_unique<Listener>(*this)) {}
PeerNames::~PeerNames() = default;

fdds::DomainParticipantListener* PeerNames::listener() { return listener_.get(); }

void PeerNames::set(const GuidPrefix& prefix, const std::string& name) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    names_[prefix] = name;
  }
  known_.notify_all();
}

std::string PeerNames::wait_name(const GuidPrefix& prefix, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  known_.wait_for(lock, timeout, [&] { return names_.count(prefix) > 0; });
  auto it = names_.find(prefix);
  return it == names_.end() ? std::string() : it->second;
}

std::string PeerNames::name(const GuidPrefix& prefix) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = names_.find(prefix);
  return it == names_.end() ? std::string() : it->second;
}

}  // namespace despin::dds
