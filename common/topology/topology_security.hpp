// DDS Security documents made from the topology (docs/security.md): the governance document
// of the domain and one permissions document per process, whose grants are exactly the
// process's publishes/subscribes of deploy/topology/despin.topology ("*" expands to every
// topic of the topology, so a topic added later is granted only where the topology says).
// The XML is plain text here; deploy/security/make-pki.sh signs it (S/MIME) with the CA.
#pragma once

#include <string>
#include <vector>

#include "topology/topology.hpp"

namespace despin::topology {

struct DomainRange {
  int min = 0;    // DDS domain ids the documents cover (RTPS port mapping allows 0..232)
  int max = 232;
};

// "0-232" or "190" -> range; throws std::invalid_argument naming the text and the allowed range.
DomainRange parse_domain_range(const std::string& text);

// The laser command path: the types whose writers' submessages are also protected with a
// key of that writer, given only to the readers the permissions allow (docs/security.md).
const std::vector<std::string>& command_path_types();
inline constexpr const char* kCommandPathProtection = "SIGN";

// The governance: no unauthenticated participants, join and read/write access control on,
// every RTPS message between authenticated participants ENCRYPTed, discovery and liveliness
// ENCRYPTed, the command path's submessages also protected (kCommandPathProtection), no
// second (payload) encryption (docs/security.md says why).
std::string governance_xml(const DomainRange& domains);

struct GrantValidity {
  std::string not_before = "2020-01-01T00:00:00";  // UTC, xs:dateTime without zone
  std::string not_after = "2035-01-01T00:00:00";
};

// The DDS topic names a process may publish / subscribe, in topology order.
std::vector<std::string> granted_topics(const Process& p, bool publish);

// The permissions document of process `p` for the identity `subject_name` (RFC 4514 order
// as both vendors compare it, e.g. "CN=despin-twin,O=despin,C=NL"): one grant, one allow
// rule with its published and subscribed topics (partitions '*'), default DENY.
std::string permissions_xml(const Process& p, const std::string& subject_name,
                            const DomainRange& domains, const GrantValidity& validity);

}  // namespace despin::topology
