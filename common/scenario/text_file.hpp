// Reads a protobuf text-format file into a message, reporting syntax errors as file:line:col.
#pragma once

#include <string>

#include "scenario/scenario_error.hpp"

namespace google::protobuf {
class Message;
}

namespace despin::scenario {

// Absolute, lexically normalised form of `path` (relative paths against the working dir).
std::string absolute_path(const std::string& path);
// `path` if absolute, else `base_dir / path`, normalised.
std::string resolve_against(const std::string& base_dir, const std::string& path);

// Largest scenario or material-library file read_text_file accepts.
inline constexpr unsigned long long kMaxTextFileBytes = 16ull << 20;

// Reads the whole file (regular files only, at most kMaxTextFileBytes); on failure adds "file: cannot read ..." to `problems` and returns false.
bool read_text_file(const std::string& path, std::string& contents, Problems& problems);

// Parses `text` into `message` (cleared first). Every syntax error and unknown field goes to
// `problems` as "file:line:col: message" with 1-based line and column. Returns true on success.
bool parse_text_format(const std::string& text, google::protobuf::Message& message,
                       Problems& problems);

}  // namespace despin::scenario
