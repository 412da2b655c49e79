#include "recorder.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "despin.h"  // idlc output: despin_ServiceStatus
#include "mcap/despin_schemas.hpp"

namespace despin::ground {
Recorder::Recorder(mcap::MessageSink& sink, RecorderOptions options) : sink_(sink), opt_(std::move(options)) {
  const auto selected = select_topics(opt_.topics);
  participant_ = create_participant(opt_.security_dir, "despin-recorder");
  try {
    nudger_ = std::make_unique<DiscoveryNudger>(participant_);  // first: it follows discovery from the start
    for (const CycloneTopic* t : selected) {
      Input in;
      in.topic = t;
      const std::uint16_t schema = sink_.add_schema(mcap::despin_schema(t->type));
      in.channel = sink_.add_channel(mcap::despin_channel(t->type, schema));
      counters_[std::string(t->topic)];
      input_of_channel_[in.channel] = inputs_.size();
      inputs_.push_back(in);
    }
    if (opt_.derived_channels) derived_ = std::make_unique<RecordedDerived>(sink_);
    readers_ = std::make_unique<RawSampleReaders>(
        participant_, selected, [this](std::size_t i, std::vector<RawSample>&& batch) { on_samples(i, std::move(batch)); });
    // The heartbeat is worth less than the recording: a PKI made before the recorder could
    // publish it (its permissions do not grant ServiceStatus) costs the heartbeat, said once.
    const CycloneTopic& st = cyclone_topic("despin_ServiceStatus");
    const dds_entity_t topic = check(dds_create_topic(participant_, st.descriptor, std::string(st.topic).c_str(), nullptr, nullptr),
                                     "dds_create_topic despin_ServiceStatus");
    dds_qos_t* q = writer_qos(st);
    // Not into its own recording: its counters are in FILE.counters.json, and a recording
    // replayed into another recorder must not mix two recorders' heartbeats on one key.
    dds_qset_ignorelocal(q, DDS_IGNORELOCAL_PARTICIPANT);
    status_writer_ = dds_create_writer(participant_, topic, q, nullptr);
    dds_delete_qos(q);
    if (status_writer_ < 0) {
      std::fprintf(stderr, "despin-recorder: no heartbeat (ServiceStatus writer: %s; on a secure domain re-run "
                           "deploy/security/make-pki.sh for the current permissions); recording goes on\n",
                   dds_strretcode(status_writer_));
      status_writer_ = 0;
    }
  } catch (...) {
    nudger_.reset();
    dds_delete(participant_);
    throw;
  }
  sink_.flush();
  writer_ = std::thread([this] { write_loop(); });
  readers_->start();
}

Recorder::~Recorder() {
  try {
    stop();
  } catch (...) {
  }
}

void Recorder::on_samples(std::size_t input, std::vector<RawSample>&& batch) {
  const Input& in = inputs_[input];
  std::lock_guard lock(mu_);
  auto& c = counters_[std::string(in.topic->topic)];
  for (auto& s : batch) {
    ++c.received;
    if (queue_bytes_ + s.data.size() > opt_.max_queue_bytes) {
      ++c.dropped;
      continue;
    }
    queue_bytes_ += s.data.size();
    queue_.push_back(Sample{in.channel, s.log_time_ns, s.publish_time_ns, std::move(s.data)});
  }
  cv_.notify_one();
}

void Recorder::write_loop() {
  auto next_flush = std::chrono::steady_clock::now() + opt_.flush_interval;
  std::unique_lock lock(mu_);
  while (true) {
    cv_.wait_until(lock, next_flush, [&] { return !queue_.empty() || taking_done_; });
    std::deque<Sample> work;
    work.swap(queue_);
    queue_bytes_ = 0;
    const bool done = taking_done_ && work.empty();
    lock.unlock();
    try {
      for (auto& s : work) {
        Input& in = inputs_[input_of_channel_.at(s.channel)];
        sink_.write(mcap::MessageRef{s.channel, in.sequence++, s.log_time_ns, s.publish_time_ns, s.data});
        if (derived_) derived_->on_written(in.topic->topic, s.data, s.log_time_ns, s.publish_time_ns);
      }
      if (std::chrono::steady_clock::now() >= next_flush || done) {
        sink_.flush();
        next_flush = std::chrono::steady_clock::now() + opt_.flush_interval;
      }
    } catch (const std::exception& e) {
      lock.lock();
      error_ = e.what();
      for (auto& s : work) ++counters_[std::string(inputs_[input_of_channel_.at(s.channel)].topic->topic)].dropped;
      if (done) return;
      continue;
    }
    lock.lock();
    for (auto& s : work) ++counters_[std::string(inputs_[input_of_channel_.at(s.channel)].topic->topic)].written;
    if (done) return;
  }
}

void Recorder::beat(bool stopping) {
  if (stopped_ || status_writer_ == 0) return;
  std::uint64_t received = 0, written = 0, dropped = 0;
  {
    std::lock_guard lock(mu_);
    for (const auto& [t, c] : counters_) {
      received += c.received;
      written += c.written;
      dropped += c.dropped;
    }
  }
  const std::string detail = "recording: " + std::to_string(written) + " written, " + std::to_string(dropped) + " dropped";
  despin_ServiceStatus s{};
  s.seq = ++beat_seq_;
  s.service_name = const_cast<char*>("despin-recorder");
  s.target_id = const_cast<char*>("");
  s.state = stopping ? despin_SERVICE_STOPPING : despin_SERVICE_RUNNING;
  s.samples_in = received;
  s.samples_out = written;
  s.samples_dropped = dropped;
  s.detail = const_cast<char*>(detail.c_str());
  dds_write(status_writer_, &s);  // a heartbeat that cannot be sent is not worth stopping the recording for
}

void Recorder::stop() {
  if (stopped_) return;
  beat(true);
  stopped_ = true;
  readers_->stop();   // after its last take: nothing more is queued
  {
    std::lock_guard lock(mu_);
    taking_done_ = true;
    cv_.notify_one();
  }
  if (writer_.joinable()) writer_.join();
  nudger_.reset();
  dds_delete(participant_);
  if (!error_.empty()) throw std::runtime_error("recorder: writing the recording failed: " + error_);
}

bool Recorder::wait_for_writers(const std::string& topic, int n, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    if (inputs_[i].topic->topic != topic) continue;
    while (true) {
      if (readers_->matched_writers(i) >= n) return true;
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  throw std::invalid_argument("wait_for_writers: topic " + topic + " is not recorded");
}

std::map<std::string, TopicCounters> Recorder::counters() const {
  std::lock_guard lock(mu_);
  return counters_;
}

std::uint64_t Recorder::dropped() const {
  std::lock_guard lock(mu_);
  std::uint64_t n = 0;
  for (const auto& [t, c] : counters_) n += c.dropped;
  return n;
}

std::string Recorder::error() const {
  std::lock_guard lock(mu_);
  return error_;
}

}  // namespace despin::ground
