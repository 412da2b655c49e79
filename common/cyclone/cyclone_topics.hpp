// The ground segment's view of despin's topics on Cyclone DDS 0.10 (C API): the idlc type
// descriptor of each topic, the QoS matching the onboard Fast DDS profiles of
// deploy/dds/fastdds-loopback.xml (Cyclone 0.10 has no XML QoS profiles, so the mirror
// lives here, documented in docs/mcap.md), and a participant bound to loopback.
#pragma once

#include <dds/dds.h>

#include "participant_index_env.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace despin::ground {

struct CycloneTopic {
  std::string_view type;    // "TwinState"
  std::string_view topic;   // "despin_TwinState"
  std::string_view profile; // "despin_pulse_cycle": the onboard QoS profile this mirrors
  const dds_topic_descriptor_t* descriptor;
};

// Every topic of the topology (deploy/topology/despin.topology), in its order.
const std::vector<CycloneTopic>& cyclone_topics();
// The entry of a topic name, or throws std::invalid_argument listing the known topics.
const CycloneTopic& cyclone_topic(std::string_view topic);
// Topic names from a comma-separated list ("" = every despin topic), each validated.
std::vector<const CycloneTopic*> select_topics(const std::string& comma_list);

// QoS of a reader (recorder) or writer (replay) of a topic; caller dds_delete_qos()es it.
// Readers keep a deep history so the recorder never loses a sample to history depth;
// writers offer what the Fast DDS readers of that topic request (durability, liveliness
// lease, deadline).
dds_qos_t* reader_qos(const CycloneTopic& t);
dds_qos_t* writer_qos(const CycloneTopic& t);

// Creates a participant on DESPIN_DOMAIN_ID (default 0). When CYCLONEDDS_URI is unset it
// is set to the source tree's deploy/dds/cyclonedds-loopback.xml first, so the ground
// segment never binds to a non-loopback interface by default. With a security_dir
// (--security-dir, deploy/security/make-pki.sh) the participant uses DDS Security with the
// identity of topology process `process` (cyclone/cyclone_security.hpp). Throws on failure.
// DESPIN_PARTICIPANT_INDEX_MAX, when set, bounds the participant indices it probes and may take.
dds_entity_t create_participant(const std::string& security_dir = {}, const std::string& process = {});
int domain_id_from_env();
// DESPIN_PARTICIPANT_INDEX_MAX (participant_index_env.hpp): -1 when unset; throws
// std::invalid_argument outside 0..kParticipantIndexMaxLimit.
int participant_index_max_from_env();

// Throws std::runtime_error("<what>: <dds_strretcode>") when rc < 0; returns rc.
dds_return_t check(dds_return_t rc, const std::string& what);

}  // namespace despin::ground
