#include "topology/topology_docs.hpp"

#include <sstream>
#include <stdexcept>

#include "topology/topology.hpp"

namespace despin::topology {

namespace {

std::string join(const google::protobuf::RepeatedPtrField<std::string>& list) {
  std::string s;
  for (const auto& x : list) s += (s.empty() ? "" : ", ") + (x == "*" ? std::string("every topic") : x);
  return s;
}

// Processes that name the type explicitly (wildcards are said once under the table).
std::string explicit_endpoints(const std::string& type, bool writers) {
  std::string s;
  for (const auto& p : despin_topology().process()) {
    const auto& list = writers ? p.publishes() : p.subscribes();
    for (const auto& t : list)
      if (t == type) s += (s.empty() ? "" : ", ") + p.name();
  }
  return s.empty() ? "—" : s;
}

const char* launch_name(Launch l) {
  switch (l) {
    case ALWAYS: return "always";
    case CLOSED_LOOP: return "closed loop";
    case RECORDING: return "recording";
    case SUPERVISOR: return "supervisor";
    case BY_HAND: return "by hand";
    case CONSOLE: return "console";
    default: return "?";
  }
}

}  // namespace

std::string launch_file_text() {
  std::ostringstream o;
  o << "# Generated from deploy/topology/despin.topology by `despin topology launch`: do not edit.\n"
       "# despin distributed run: the processes and their flags (plain launch description).\n"
       "# One line per process: NAME  COMMAND...   ($DOMAIN = DDS domain id, $PROFILE = Fast DDS\n"
       "# profile file, $TARGET = target id; deploy/launch/run.sh substitutes them).\n#\n"
       "# Wiring (topics and QoS in docs/dds.md):\n";
  for (const auto& p : despin_topology().process()) {
    o << "#   " << p.name() << " [" << p.host() << ", " << launch_name(p.launch()) << "]\n";
    if (p.publishes_size() > 0) o << "#       writes " << join(p.publishes()) << "\n";
    if (p.subscribes_size() > 0) o << "#       reads  " << join(p.subscribes()) << "\n";
  }
  o << "#\n# Order does not matter: every service waits for its peers (--discovery-timeout) and for\n"
       "# RunControl START. `despin run SCENARIO --mode distributed` starts the 'always' services\n"
       "# itself (and despin-plant in closed-loop runs, despin-recorder when recording).\n";
  for (const auto& p : despin_topology().process()) {
    if (p.launch() != ALWAYS && p.launch() != CLOSED_LOOP) continue;
    const std::string line = p.name() + "  " + p.name() +
                             " --domain $DOMAIN --dds-profile $PROFILE --target-id $TARGET --observers despin\n";
    if (p.launch() == CLOSED_LOOP) {
      o << "# closed-loop scenarios only (resync policy reset or filter): uncomment\n# " << line;
    } else {
      o << line;
    }
  }
  return o.str();
}

std::string types_table_markdown() {
  std::ostringstream o;
  o << "| type | key | written by | read by | content |\n|---|---|---|---|---|\n";
  for (const auto& t : despin_topology().topic()) {
    o << "| `" << t.type() << "` | " << (t.key().empty() ? "—" : t.key()) << " | "
      << explicit_endpoints(t.type(), true) << " | " << explicit_endpoints(t.type(), false) << " | "
      << t.content() << " |\n";
  }
  std::string every_r, every_w;
  for (const auto& p : despin_topology().process()) {
    for (const auto& x : p.subscribes())
      if (x == "*") every_r += (every_r.empty() ? "" : ", ") + p.name();
    for (const auto& x : p.publishes())
      if (x == "*") every_w += (every_w.empty() ? "" : ", ") + p.name();
  }
  if (!every_r.empty()) o << "\nEvery topic is also read by " << every_r << ".";
  if (!every_w.empty()) o << (every_r.empty() ? "\n" : " ") << "Any topic may be republished by " << every_w << ".";
  o << "\n";
  return o.str();
}

std::string profiles_table_markdown() {
  std::ostringstream o;
  o << "| profile | QoS | topics | why |\n|---|---|---|---|\n";
  for (const auto& p : despin_topology().profile()) {
    std::string topics;
    for (const auto& t : despin_topology().topic())
      if (t.profile() == p.name()) topics += (topics.empty() ? "" : ", ") + ("`" + t.name() + "`");
    o << "| `" << p.name() << "` | " << p.qos() << " | " << topics << " | " << p.why() << " |\n";
  }
  return o.str();
}

namespace {
std::pair<size_t, size_t> block_range(const std::string& doc, const std::string& name) {
  const std::string open = "<!-- topology:" + name + " -->\n", close = "<!-- /topology:" + name + " -->";
  const size_t a = doc.find(open);
  const size_t b = a == std::string::npos ? a : doc.find(close, a);
  if (a == std::string::npos || b == std::string::npos)
    throw std::runtime_error("markers '" + open.substr(0, open.size() - 1) + "' ... '" + close + "' not found");
  return {a + open.size(), b};
}
}  // namespace

std::string replace_marked_block(const std::string& doc, const std::string& name, const std::string& block) {
  const auto [a, b] = block_range(doc, name);
  return doc.substr(0, a) + block + doc.substr(b);
}

std::string marked_block(const std::string& doc, const std::string& name) {
  const auto [a, b] = block_range(doc, name);
  return doc.substr(a, b - a);
}

}  // namespace despin::topology
