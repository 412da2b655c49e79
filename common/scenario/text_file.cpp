// Text-format parsing with located errors.
#include "scenario/text_file.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/message.h>
#include <google/protobuf/text_format.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace despin::scenario {
namespace {

namespace fs = std::filesystem;

// The protobuf tokenizer's column rule: a tab advances to the next multiple of 8.
int advance_column(int column, char c) { return c == '\t' ? column + 8 - column % 8 : column + 1; }

// The last "quoted" token of a parser message (the offending field name or value), or "".
std::string last_quoted(const std::string& message) {
  const size_t end = message.rfind('"');
  if (end == std::string::npos || end == 0) return "";
  const size_t begin = message.rfind('"', end - 1);
  if (begin == std::string::npos) return "";
  return message.substr(begin + 1, end - begin - 1);
}

// Forwards parser errors to Problems with 1-based line:column. The parser reports some
// errors (unknown field, bad value) at the token *after* the culprit; the position is moved
// back to the start of the quoted culprit when it is found earlier in the text.
class LocatedErrorCollector final : public google::protobuf::io::ErrorCollector {
 public:
  LocatedErrorCollector(const std::string& text, Problems& problems)
      : text_(text), problems_(problems) {
    line_starts_.push_back(0);
    for (size_t i = 0; i < text_.size(); ++i)
      if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (line < 0 || static_cast<size_t>(line) >= line_starts_.size()) {
      problems_.add(message);
    } else {
      locate_culprit(line, column, last_quoted(message));
      problems_.add_at(line + 1, column + 1, message);
    }
    ++errors_;
  }
  void AddWarning(int line, google::protobuf::io::ColumnNumber column,
                  const std::string& message) override {
    // Warnings (e.g. deprecated syntax) are errors here: a scenario must parse cleanly.
    AddError(line, column, "warning treated as error: " + message);
  }
  int errors() const { return errors_; }

 private:
  size_t offset_of(int line, int column) const {
    size_t i = line_starts_[static_cast<size_t>(line)];
    for (int c = 0; i < text_.size() && text_[i] != '\n' && c < column; ++i)
      c = advance_column(c, text_[i]);
    return i;
  }
  // Moves (line, column) to the last occurrence of `token` that starts at or before the
  // reported position, if there is one on the same or the previous lines.
  void locate_culprit(int& line, int& column, const std::string& token) const {
    if (token.empty()) return;
    const size_t at = offset_of(line, column);
    const size_t found = text_.rfind(token, at);
    if (found == std::string::npos) return;
    int l = line;
    while (l > 0 && line_starts_[static_cast<size_t>(l)] > found) --l;
    if (line - l > 1) return;  // too far back to be the culprit
    int c = 0;
    for (size_t i = line_starts_[static_cast<size_t>(l)]; i < found; ++i) c = advance_column(c, text_[i]);
    line = l;
    column = c;
  }

  const std::string& text_;
  std::vector<size_t> line_starts_;
  Problems& problems_;
  int errors_ = 0;
};

}  // namespace

std::string absolute_path(const std::string& path) {
  return fs::absolute(fs::path(path)).lexically_normal().string();
}

std::string resolve_against(const std::string& base_dir, const std::string& path) {
  const fs::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(base_dir) / p).lexically_normal().string();
}

bool read_text_file(const std::string& path, std::string& contents, Problems& problems) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    problems.add("cannot read: file does not exist");
    return false;
  }
  if (fs::is_directory(path, ec)) {
    problems.add("cannot read: is a directory, not a file");
    return false;
  }
  // A FIFO or a character device would be read forever (or block on open): regular files only.
  if (!fs::is_regular_file(path, ec)) {
    problems.add("cannot read: not a regular file (a device, FIFO or socket)");
    return false;
  }
  const auto size = fs::file_size(path, ec);
  if (!ec && size > kMaxTextFileBytes) {
    problems.add("cannot read: " + std::to_string(size) + " bytes; a text file here is at most " +
                 std::to_string(kMaxTextFileBytes) + " bytes (16 MiB)");
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    problems.add("cannot read: open failed");
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  contents = ss.str();
  return true;
}

bool parse_text_format(const std::string& text, google::protobuf::Message& message,
                       Problems& problems) {
  message.Clear();
  LocatedErrorCollector collector(text, problems);
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&collector);
  parser.AllowUnknownField(false);
  parser.AllowUnknownExtension(false);
  const bool ok = parser.ParseFromString(text, &message);
  if (!ok && collector.errors() == 0) problems.add("text-format parse failed");
  return ok && collector.errors() == 0;
}

}  // namespace despin::scenario
