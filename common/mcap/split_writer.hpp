// A MessageSink that writes a series of MCAP files, starting the next one when the
// current file reaches max_bytes or its messages span max_duration_ns of log time.
// Files are "<base>.mcap", "<base>_001.mcap", ...; every file is complete on its own
// (all schemas and channels are registered again in each).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mcap/writer.hpp"

namespace despin::mcap {

struct SplitOptions {
  std::uint64_t max_bytes = 0;         // 0: no size limit
  std::uint64_t max_duration_ns = 0;   // 0: no duration limit
};

class SplittingWriter : public MessageSink {
 public:
  // path: the first file, e.g. OUT/run.mcap (later ones: OUT/run_001.mcap ...).
  SplittingWriter(std::string path, WriterOptions writer, SplitOptions split);
  ~SplittingWriter() override;

  std::uint16_t add_schema(const Schema& schema) override;
  std::uint16_t add_channel(const Channel& channel) override;
  void write(const MessageRef& message) override;
  void add_metadata(const Metadata& metadata) override;  // into the current part
  void flush() override;
  void close() override;

  const std::vector<std::string>& files() const { return files_; }

 private:
  void open_next();
  std::string path_for(std::size_t index) const;

  std::string path_;
  WriterOptions wopt_;
  SplitOptions sopt_;
  std::unique_ptr<Writer> current_;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<std::string> files_;
  bool have_first_ = false;
  std::uint64_t first_log_time_ = 0;
};

}  // namespace despin::mcap
