// Where an MCAP writer's bytes go: a file (written with write(2) and flushed to the
// kernel on flush(), so a killed process leaves every flushed byte on disk) or memory.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "mcap/byte_io.hpp"

namespace despin::mcap {

class ByteSink {
 public:
  virtual ~ByteSink() = default;
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
  virtual void flush() {}
  virtual void close() {}
};

class FileSink : public ByteSink {
 public:
  // Creates or truncates path; throws std::runtime_error naming the path on failure.
  // fsync_on_flush: flush() also asks the kernel to reach the disk (power-loss safety).
  explicit FileSink(const std::string& path, bool fsync_on_flush = false);
  ~FileSink() override;
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;

  void write(std::span<const std::uint8_t> bytes) override;
  void flush() override;
  void close() override;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  bool fsync_ = false;
};

class MemorySink : public ByteSink {
 public:
  void write(std::span<const std::uint8_t> bytes) override { bytes_.insert(bytes_.end(), bytes.begin(), bytes.end()); }
  const Bytes& bytes() const { return bytes_; }

 private:
  Bytes bytes_;
};

// Counts bytes only (benchmarks and tests without disk).
class NullSink : public ByteSink {
 public:
  void write(std::span<const std::uint8_t> bytes) override { size_ += bytes.size(); }
  std::uint64_t size() const { return size_; }

 private:
  std::uint64_t size_ = 0;
};

}  // namespace despin::mcap
