// Command-line overrides ("--set laser.rep_rate_hz=100") applied through protobuf reflection.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario_error.hpp"

namespace google::protobuf {
class Message;
}

namespace despin::scenario {

struct Override {
  std::string path;   // dotted field path from the message root, e.g. "laser.rep_rate_hz"
  std::string value;  // text value: a number, true/false, an enum name or a string
};

// Splits "a.b.c=value" at the first '='. Throws ScenarioError when there is no '=' or the
// path is empty or has an empty component.
Override parse_override(const std::string& text);

// Sets the field named by `ov.path` in `root`: walks singular sub-messages (selecting a
// oneof member clears its siblings, as when written in the file) and parses the value by the
// field's type (double/float, int32/int64/uint32/uint64, bool, string, enum by name or
// number). Problems go to `problems` prefixed "override 'path=value': ..."; a bad path
// names the path and lists the fields available at the failing level; a bad value names the
// field and its type. Returns true when the field was set; on failure `root` is unchanged.
bool apply_override(google::protobuf::Message& root, const Override& ov, Problems& problems);

}  // namespace despin::scenario
