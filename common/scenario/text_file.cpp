// Text-format parsing with located errors.
#include "scenario/text_file.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/message.h>
#include <google/protobuf/text_format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace despin::scenario {
namespace {

namespace fs = std::filesystem;

// Forwards parser errors to Problems. The parser counts lines and columns from 0.
class LocatedErrorCollector final : public google::protobuf::io::ErrorCollector {
 public:
  explicit LocatedErrorCollector(Problems& problems) : problems_(problems) {}
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (line < 0) {
      problems_.add(message);
    } else {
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
  LocatedErrorCollector collector(problems);
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&collector);
  parser.AllowUnknownField(false);
  parser.AllowUnknownExtension(false);
  const bool ok = parser.ParseFromString(text, &message);
  if (!ok && collector.errors() == 0) problems.add("text-format parse failed");
  return ok && collector.errors() == 0;
}

}  // namespace despin::scenario
