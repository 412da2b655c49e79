#include "topology/topology.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <cctype>
#include <set>
#include <stdexcept>

#include "topology_text.hpp"  // generated: kDespinTopologyText

namespace despin::topology {

namespace {

// Collects parse errors with their line and column.
class Collector : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, int column, const std::string& message) override {
    errors += (errors.empty() ? "" : "; ") + std::string("line ") + std::to_string(line + 1) + ":" +
              std::to_string(column + 1) + ": " + message;
  }
  std::string errors;
};

bool wildcard(const google::protobuf::RepeatedPtrField<std::string>& list, std::string_view type) {
  for (const auto& t : list)
    if (t == "*" || t == type) return true;
  return false;
}

void check(const Topology& t, const std::string& origin) {
  const auto fail = [&](const std::string& what) { throw std::runtime_error(origin + ": " + what); };
  std::set<std::string> profiles, types, names, processes;
  for (const auto& p : t.profile())
    if (p.name().empty() || !profiles.insert(p.name()).second) fail("profile '" + p.name() + "' empty or declared twice");
  for (const auto& x : t.topic()) {
    if (x.type().empty() || !types.insert(x.type()).second) fail("topic type '" + x.type() + "' empty or declared twice");
    if (x.name().empty() || !names.insert(x.name()).second) fail("topic name '" + x.name() + "' empty or declared twice");
    for (char c : x.name())
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
        fail("topic name '" + x.name() + "': only [A-Za-z0-9_] (Cyclone DDS 0.10 refuses others)");
    if (!profiles.count(x.profile())) fail("topic " + x.type() + ": profile '" + x.profile() + "' is not declared");
  }
  for (const auto& p : t.process()) {
    if (p.name().empty() || !processes.insert(p.name()).second) fail("process '" + p.name() + "' empty or declared twice");
    if (p.launch() == LAUNCH_UNSPECIFIED) fail("process " + p.name() + ": launch is not set");
    if (p.vendor() == VENDOR_UNSPECIFIED) fail("process " + p.name() + ": vendor is not set");
    for (const auto* list : {&p.publishes(), &p.subscribes()})
      for (const auto& e : *list)
        if (e != "*" && !types.count(e)) fail("process " + p.name() + ": topic type '" + e + "' is not declared");
  }
}

}  // namespace

Topology parse_topology(std::string_view text, const std::string& origin) {
  Topology t;
  google::protobuf::TextFormat::Parser parser;
  Collector errors;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(std::string(text), &t)) throw std::runtime_error(origin + ": " + errors.errors);
  check(t, origin);
  return t;
}

const Topology& despin_topology() {
  static const Topology t = parse_topology(kDespinTopologyText, "deploy/topology/despin.topology");
  return t;
}

const Topic& topic(std::string_view type) {
  std::string known;
  for (const auto& x : despin_topology().topic()) {
    if (x.type() == type) return x;
    known += (known.empty() ? "" : ", ") + x.type();
  }
  throw std::invalid_argument("type '" + std::string(type) + "' is not a topic of the topology (known: " + known + ")");
}

const Topic* find_topic_by_name(std::string_view name) {
  for (const auto& x : despin_topology().topic())
    if (x.name() == name) return &x;
  return nullptr;
}

const Process& process(std::string_view name) {
  std::string known;
  for (const auto& p : despin_topology().process()) {
    if (p.name() == name) return p;
    known += (known.empty() ? "" : ", ") + p.name();
  }
  throw std::invalid_argument("process '" + std::string(name) + "' is not in the topology (known: " + known + ")");
}

const Profile& profile(std::string_view name) {
  for (const auto& p : despin_topology().profile())
    if (p.name() == name) return p;
  throw std::invalid_argument("QoS profile '" + std::string(name) + "' is not in the topology");
}

bool publishes(const Process& p, std::string_view type) { return wildcard(p.publishes(), type); }
bool subscribes(const Process& p, std::string_view type) { return wildcard(p.subscribes(), type); }

bool in_run(const Process& p, const RunSet& run) {
  switch (p.launch()) {
    case ALWAYS: case SUPERVISOR: return true;
    case CLOSED_LOOP: return run.closed_loop;
    case RECORDING: return run.recording;
    case CONSOLE: return run.console;
    default: return false;
  }
}

std::vector<const Process*> services_to_launch(const RunSet& run) {
  std::vector<const Process*> out;
  for (const auto& p : despin_topology().process())
    if ((p.launch() == ALWAYS || (p.launch() == CLOSED_LOOP && run.closed_loop))) out.push_back(&p);
  return out;
}

std::vector<const Process*> writers_of(std::string_view type, const RunSet& run) {
  std::vector<const Process*> out;
  for (const auto& p : despin_topology().process())
    if (in_run(p, run) && publishes(p, type)) out.push_back(&p);
  return out;
}

std::vector<const Process*> readers_of(std::string_view type, const RunSet& run) {
  std::vector<const Process*> out;
  for (const auto& p : despin_topology().process())
    if (in_run(p, run) && subscribes(p, type)) out.push_back(&p);
  return out;
}

std::string names(const std::vector<const Process*>& ps) {
  std::string s;
  for (const auto* p : ps) s += (s.empty() ? "" : ", ") + p->name();
  return s;
}

}  // namespace despin::topology
