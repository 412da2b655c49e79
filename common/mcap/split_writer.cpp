#include "mcap/split_writer.hpp"

#include <cstdio>

namespace despin::mcap {

SplittingWriter::SplittingWriter(std::string path, WriterOptions writer, SplitOptions split)
    : path_(std::move(path)), wopt_(std::move(writer)), sopt_(split) {
  open_next();
}

SplittingWriter::~SplittingWriter() {
  try {
    close();
  } catch (...) {
  }
}

std::string SplittingWriter::path_for(std::size_t index) const {
  if (index == 0) return path_;
  std::string stem = path_;
  std::string ext;
  if (auto dot = stem.rfind('.'); dot != std::string::npos && stem.find('/', dot) == std::string::npos) {
    ext = stem.substr(dot);
    stem.resize(dot);
  }
  char num[32];
  std::snprintf(num, sizeof num, "_%03zu", index);
  return stem + num + ext;
}

void SplittingWriter::open_next() {
  if (current_) current_->close();
  files_.push_back(path_for(files_.size()));
  current_ = std::make_unique<Writer>(files_.back(), wopt_);
  for (const auto& s : schemas_) current_->add_schema(s);
  for (const auto& c : channels_) current_->add_channel(c);
  have_first_ = false;
}

std::uint16_t SplittingWriter::add_schema(const Schema& schema) {
  Schema s = schema;
  s.id = current_->add_schema(schema);
  schemas_.push_back(s);
  return s.id;
}

std::uint16_t SplittingWriter::add_channel(const Channel& channel) {
  Channel c = channel;
  c.id = current_->add_channel(channel);
  channels_.push_back(c);
  return c.id;
}

void SplittingWriter::write(const MessageRef& m) {
  if (!current_) throw std::logic_error("mcap::SplittingWriter: write after close");
  const bool too_big = sopt_.max_bytes && current_->statistics().message_count > 0 &&
                       current_->size_estimate() + Writer::message_cost(m.data.size()) > sopt_.max_bytes;
  const bool too_long = sopt_.max_duration_ns && have_first_ && m.log_time_ns >= first_log_time_ &&
                        m.log_time_ns - first_log_time_ >= sopt_.max_duration_ns;
  if (too_big || too_long) open_next();
  if (!have_first_) {
    have_first_ = true;
    first_log_time_ = m.log_time_ns;
  }
  current_->write(m);
}

void SplittingWriter::add_metadata(const Metadata& metadata) {
  if (!current_) throw std::logic_error("mcap::SplittingWriter: add_metadata after close");
  current_->add_metadata(metadata);
}

void SplittingWriter::flush() {
  if (current_) current_->flush();
}

void SplittingWriter::close() {
  if (!current_) return;
  current_->close();
  current_.reset();
}

}  // namespace despin::mcap
