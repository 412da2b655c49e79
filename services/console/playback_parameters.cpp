#include "playback_parameters.hpp"

#include <nlohmann/json.hpp>

#include "foxglove_protocol.hpp"

namespace despin::console {
namespace {
using nlohmann::json;

const char* const kNames[] = {"playback.paused",   "playback.rate",       "playback.seek_s", "playback.position_s",
                              "playback.duration_s", "playback.seeks", "playback.done"};

json value_of(const PlaybackState& s, std::string_view name) {
  if (name == "playback.paused") return s.paused;
  if (name == "playback.rate") return s.rate;
  if (name == "playback.seek_s") return s.seek_s;
  if (name == "playback.position_s") return s.position_s;
  if (name == "playback.duration_s") return s.duration_s;
  if (name == "playback.seeks") return s.seeks;
  return s.done;
}

bool known(std::string_view name) {
  for (const char* n : kNames)
    if (name == n) return true;
  return false;
}

// Applies one parameter; "" or the reason it was refused.
std::string apply(const std::string& name, const json& v, PlaybackControl& c) {
  if (!known(name)) return "unknown parameter \"" + name + "\" (playback.paused, playback.rate, playback.seek_s)";
  if (name == "playback.paused") {
    if (!v.is_boolean()) return "playback.paused: a boolean expected";
    c.set_paused(v.get<bool>());
  } else if (name == "playback.rate") {
    if (!v.is_number() || v.get<double>() < 0 || v.get<double>() > 1e6)
      return "playback.rate " + v.dump() + ": allowed range 0..1e6 (0: as fast as possible)";
    c.set_rate(v.get<double>());
  } else if (name == "playback.seek_s") {
    const double d = c.state().duration_s;
    if (!v.is_number() || v.get<double>() < 0 || v.get<double>() > d)
      return "playback.seek_s " + v.dump() + ": allowed range 0.." + std::to_string(d) + " s (the recording's length)";
    c.seek(v.get<double>());
  } else {
    return name + " is read-only";
  }
  return "";
}

}  // namespace

std::optional<std::vector<std::string>> handle_parameter_request(std::string_view text, PlaybackControl& control) {
  const json m = json::parse(text, nullptr, false);
  if (!m.is_object() || !m.contains("op") || !m["op"].is_string()) return std::nullopt;
  const std::string op = m["op"];
  if (op != "getParameters" && op != "setParameters") return std::nullopt;
  std::vector<std::string> out;
  std::vector<std::string> names;
  if (op == "getParameters") {
    if (!m.contains("parameterNames") || !m["parameterNames"].is_array())
      return std::vector<std::string>{status_json(StatusLevel::Error, "getParameters: no \"parameterNames\" array")};
    for (const auto& n : m["parameterNames"])
      if (n.is_string()) names.push_back(n);
    if (names.empty()) names.assign(std::begin(kNames), std::end(kNames));  // the spec: empty = all
  } else {
    if (!m.contains("parameters") || !m["parameters"].is_array())
      return std::vector<std::string>{status_json(StatusLevel::Error, "setParameters: no \"parameters\" array")};
    for (const auto& p : m["parameters"]) {
      if (!p.is_object() || !p.contains("name") || !p["name"].is_string()) {
        out.push_back(status_json(StatusLevel::Error, "setParameters: a parameter without a \"name\" string"));
        continue;
      }
      const std::string name = p["name"];
      const std::string why = apply(name, p.value("value", json()), control);
      if (!why.empty()) out.push_back(status_json(StatusLevel::Error, "setParameters: " + why));
      names.push_back(name);
    }
  }
  const PlaybackState s = control.state();
  json list = json::array();
  for (const auto& n : names)
    if (known(n)) list.push_back({{"name", n}, {"value", value_of(s, n)}});
  json reply{{"op", "parameterValues"}, {"parameters", list}};
  if (m.contains("id") && m["id"].is_string()) reply["id"] = m["id"];
  out.push_back(reply.dump());  // after the statuses: a client that has the answer has them too
  return out;
}

}  // namespace despin::console
