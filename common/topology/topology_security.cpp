#include "topology/topology_security.hpp"

#include <sstream>
#include <stdexcept>

namespace despin::topology {

namespace {

std::string domains_element(const DomainRange& d, const char* indent) {
  std::ostringstream o;
  o << indent << "<domains><id_range><min>" << d.min << "</min><max>" << d.max
    << "</max></id_range></domains>\n";
  return o.str();
}

// XML text content: subject names may hold '&' or '<' (they come from a command line).
std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      default: out += c;
    }
  }
  return out;
}

void topics_rule(std::ostringstream& o, const char* element, const std::vector<std::string>& topics) {
  if (topics.empty()) return;  // no element at all: nothing granted (default DENY)
  o << "        <" << element << ">\n          <topics>\n";
  for (const auto& t : topics) o << "            <topic>" << t << "</topic>\n";
  o << "          </topics>\n          <partitions><partition>*</partition></partitions>\n";
  o << "        </" << element << ">\n";
}

}  // namespace

DomainRange parse_domain_range(const std::string& text) {
  const auto fail = [&] {
    throw std::invalid_argument("domain range '" + text + "': expected MIN-MAX or ID with 0 <= MIN <= MAX <= 230 "
                                "(Cyclone DDS 0.10 cannot parse a governance or permissions document naming 231 or 232)");
  };
  DomainRange r;
  try {
    size_t used = 0;
    r.min = std::stoi(text, &used);
    if (used == text.size()) {
      r.max = r.min;
    } else {
      if (text[used] != '-') fail();
      const std::string rest = text.substr(used + 1);
      size_t used2 = 0;
      r.max = std::stoi(rest, &used2);
      if (used2 != rest.size()) fail();
    }
  } catch (const std::logic_error&) {
    fail();
  }
  if (r.min < 0 || r.max > 230 || r.min > r.max) fail();
  return r;
}

const std::vector<std::string>& command_path_types() {
  static const std::vector<std::string> types{"AimCommand", "PulseResult", "RunControl", "ScenarioAnnouncement"};
  return types;
}

namespace {
void topic_rule(std::ostringstream& o, const std::string& expression, const char* metadata_kind) {
  o << "        <topic_rule>\n"
       "          <topic_expression>" << expression << "</topic_expression>\n"
       "          <enable_discovery_protection>true</enable_discovery_protection>\n"
       "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
       "          <enable_read_access_control>true</enable_read_access_control>\n"
       "          <enable_write_access_control>true</enable_write_access_control>\n"
       "          <metadata_protection_kind>" << metadata_kind << "</metadata_protection_kind>\n"
       "          <data_protection_kind>NONE</data_protection_kind>\n"
       "        </topic_rule>\n";
}
}  // namespace

std::string governance_xml(const DomainRange& domains) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<!-- despin governance, made by `despin topology governance` (docs/security.md) -->\n"
       "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
       "     xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
       "  <domain_access_rules>\n    <domain_rule>\n"
    << domains_element(domains, "      ")
    << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
       "      <enable_join_access_control>true</enable_join_access_control>\n"
       "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
       "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
       "      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>\n"
       "      <topic_access_rules>\n";
  // The first rule that matches a topic applies: the command path first, then the rest.
  for (const auto& t : despin_topology().topic()) {
    for (const auto& type : command_path_types())
      if (t.type() == type) topic_rule(o, t.name(), kCommandPathProtection);
  }
  topic_rule(o, "*", "NONE");
  o << "      </topic_access_rules>\n"
       "    </domain_rule>\n  </domain_access_rules>\n</dds>\n";
  return o.str();
}

std::vector<std::string> granted_topics(const Process& p, bool publish) {
  std::vector<std::string> out;
  for (const auto& t : despin_topology().topic())
    if (publish ? publishes(p, t.type()) : subscribes(p, t.type())) out.push_back(t.name());
  return out;
}

std::string permissions_xml(const Process& p, const std::string& subject_name,
                            const DomainRange& domains, const GrantValidity& validity) {
  if (subject_name.empty()) throw std::invalid_argument("permissions of " + p.name() + ": empty subject name");
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<!-- despin permissions of "
    << p.name()
    << ", made from deploy/topology/despin.topology by `despin topology permissions` -->\n"
       "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
       "     xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd\">\n"
       "  <permissions>\n    <grant name=\""
    << p.name() << "\">\n      <subject_name>" << escaped(subject_name) << "</subject_name>\n"
    << "      <validity><not_before>" << validity.not_before << "</not_before><not_after>"
    << validity.not_after << "</not_after></validity>\n      <allow_rule>\n"
    << domains_element(domains, "        ");
  topics_rule(o, "publish", granted_topics(p, true));
  topics_rule(o, "subscribe", granted_topics(p, false));
  o << "      </allow_rule>\n      <default>DENY</default>\n    </grant>\n  </permissions>\n</dds>\n";
  return o.str();
}

}  // namespace despin::topology
