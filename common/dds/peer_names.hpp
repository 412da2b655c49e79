// PeerNames: the participant name of every participant discovered on the domain, by GUID
// prefix (the first 12 bytes of each of its writers' GUIDs), kept from discovery. Readers use
// it to take a topic only from the writers the topology gives it (Reader::accept_writers_from).
// On a plain domain a name is what the peer claims; only DDS Security authenticates it
// (docs/security.md).
#pragma once

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace eprosima::fastdds::dds {
class DomainParticipantListener;
}

namespace despin::dds {

using GuidPrefix = std::array<std::uint8_t, 12>;

class PeerNames {
 public:
  PeerNames();
  ~PeerNames();
  // The Fast DDS listener to create the participant with (owned here; outlives it).
  eprosima::fastdds::dds::DomainParticipantListener* listener();
  void set(const GuidPrefix& prefix, const std::string& name);
  // "" when unknown.
  std::string name(const GuidPrefix& prefix) const;
  // The name, waiting up to `timeout` for its discovery (a writer's first sample may arrive
  // before on_participant_discovery has run for its participant).
  std::string wait_name(const GuidPrefix& prefix, std::chrono::milliseconds timeout) const;

 private:
  struct Listener;
  mutable std::mutex mutex_;
  mutable std::condition_variable known_;
  std::map<GuidPrefix, std::string> names_;
  std::unique_ptr<Listener> listener_;
};

}  // namespace despin::dds
