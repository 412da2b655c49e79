#include "dds/endpoint.hpp"

#include <algorithm>
#include <condition_variable>
#include <cstring>
#include <mutex>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/common/InstanceHandle.h>

namespace despin::dds::detail {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

eprosima::fastrtps::Duration_t to_duration(std::chrono::nanoseconds d) {
  const auto ns = std::max<std::int64_t>(0, d.count());
  constexpr std::int64_t kMaxSeconds = 0x7fffffff;
  const std::int64_t s = std::min(ns / 1'000'000'000, kMaxSeconds);
  return {static_cast<std::int32_t>(s), static_cast<std::uint32_t>(ns % 1'000'000'000)};
}

}  // namespace

// ---- writer --------------------------------------------------------------------------

struct WriterBase::Listener : fdds::DataWriterListener {
  mutable std::mutex mutex;
  mutable std::condition_variable matched_cv;
  WriterStatus status;
  // The GUID prefix of each reader matched now (Fast DDS 2.9 has no get_matched_subscriptions).
  std::vector<GuidPrefix> matched_prefixes;

  void on_publication_matched(fdds::DataWriter*,
                              const fdds::PublicationMatchedStatus& s) override {
    {
      std::lock_guard<std::mutex> lock(mutex);
      status.matched_readers = s.current_count;
      eprosima::fastrtps::rtps::GUID_t reader;
      eprosima::fastrtps::rtps::iHandle2GUID(reader, s.last_subscription_handle);
      GuidPrefix prefix{};
      std::memcpy(prefix.data(), reader.guidPrefix.value, prefix.size());
      if (s.current_count_change > 0) {
        matched_prefixes.push_back(prefix);
      } else if (s.current_count_change < 0) {
        const auto it = std::find(matched_prefixes.begin(), matched_prefixes.end(), prefix);
        if (it != matched_prefixes.end()) matched_prefixes.erase(it);
      }
    }
    matched_cv.notify_all();
  }
  void on_offered_deadline_missed(fdds::DataWriter*,
                                  const fdds::OfferedDeadlineMissedStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex);
    status.offered_deadline_missed = s.total_count;
  }
  void on_offered_incompatible_qos(fdds::DataWriter*,
                                   const fdds::OfferedIncompatibleQosStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex);
    status.incompatible_qos = s.total_count;
  }
  void on_liveliness_lost(fdds::DataWriter*, const fdds::LivelinessLostStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex);
    status.liveliness_lost = s.total_count;
  }
};

WriterBase::WriterBase(std::shared_ptr<ParticipantCore> core, fdds::Topic* topic,
                       std::string_view profile, std::chrono::nanoseconds heartbeat_period)
    : core_(std::move(core)), listener_(std::make_unique<Listener>()),
      topic_name_(topic->get_name()) {
  const std::string p(profile);
  fdds::DataWriterQos qos;
  if (core_->publisher->get_datawriter_qos_from_profile(p, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("topic '" + topic_name_ + "': no <data_writer> profile '" + p + "' in " +
                   core_->profile.path);
  }
  if (heartbeat_period.count() > 0) qos.reliable_writer_qos().times.heartbeatPeriod = to_duration(heartbeat_period);
  writer_ = core_->publisher->create_datawriter(topic, qos, listener_.get(),
                                                fdds::StatusMask::all());
  if (writer_ == nullptr) {
    throw DdsError("create_datawriter failed for topic '" + topic_name_ + "' with profile '" +
                   p + "' of " + core_->profile.path);
  }
}

WriterBase::~WriterBase() {
  core_->publisher->delete_datawriter(writer_);
}

void WriterBase::write_raw(const void* sample) {
  // DataWriter::write takes void* but only reads the sample.
  if (!writer_->write(const_cast<void*>(sample))) {
    throw DdsError("DataWriter::write failed on topic '" + topic_name_ +
                   "' (reliable history full past max_blocking_time, or sample too large)");
  }
  std::lock_guard<std::mutex> lock(listener_->mutex);
  ++listener_->status.samples_written;
}

bool WriterBase::wait_for_readers(int n, std::chrono::nanoseconds timeout) const {
  std::unique_lock<std::mutex> lock(listener_->mutex);
  return listener_->matched_cv.wait_for(
      lock, timeout, [&] { return listener_->status.matched_readers >= n; });
}

bool WriterBase::wait_for_acknowledgments(std::chrono::nanoseconds timeout) const {
  return writer_->wait_for_acknowledgments(to_duration(timeout)) == ReturnCode_t::RETCODE_OK;
}

bool WriterBase::wait_for_acknowledgments_until(std::chrono::steady_clock::time_point deadline) const {
  return wait_for_acknowledgments(
      std::max(std::chrono::steady_clock::duration::zero(), deadline - std::chrono::steady_clock::now()));
}

std::vector<std::string> WriterBase::matched_reader_names() const {
  std::vector<GuidPrefix> prefixes;
  {
    std::lock_guard<std::mutex> lock(listener_->mutex);
    prefixes = listener_->matched_prefixes;
  }
  std::vector<std::string> names;
  for (const auto& p : prefixes) names.push_back(core_->peers.name(p));
  return names;
}

WriterStatus WriterBase::status() const {
  std::lock_guard<std::mutex> lock(listener_->mutex);
  return listener_->status;
}

// ---- reader --------------------------------------------------------------------------

struct ReaderBase::Listener : fdds::DataReaderListener {
  mutable std::mutex mutex;
  mutable std::condition_variable matched_cv;
  ReaderStatus status;
  std::function<void()> on_data;
  std::vector<eprosima::fastrtps::rtps::GUID_t> matched;  // live matched writers, in match order

  void on_data_available(fdds::DataReader*) override {
    std::function<void()> cb;
    {
      std::lock_guard<std::mutex> lock(mutex);
      cb = on_data;
    }
    if (cb) cb();
  }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& s) override {
    {
      std::lock_guard<std::mutex> lock(mutex);
      status.matched_writers = s.current_count;
      const auto guid = eprosima::fastrtps::rtps::iHandle2GUID(s.last_publication_handle);
      if (s.current_count_change > 0) {
        matched.push_back(guid);
      } else if (s.current_count_change < 0) {
        matched.erase(std::remove(matched.begin(), matched.end(), guid), matched.end());
      }
    }
    matched_cv.notify_all();
  }
  void on_requested_deadline_missed(fdds::DataReader*,
                                    const fdds::RequestedDeadlineMissedStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex);
    status.requested_deadline_missed = s.total_count;
  }
  void on_liveliness_changed(fdds::DataReader*,
                             const fdds::LivelinessChangedStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex);
    status.alive_writers = s.alive_count;
    if (s.not_alive_count_change > 0) status.liveliness_lost += s.not_alive_count_change;
  }
  void on_sample_rejected(fdds::DataReader*, const fdds::SampleRejectedStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex);
    status.samples_rejected = s.total_count;
  }
  void on_requested_incompatible_qos(fdds::DataReader*,
                                     const fdds::RequestedIncompatibleQosStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex);
    status.incompatible_qos = s.total_count;
  }
  void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& s) override {
    std::lock_guard<std::mutex> lock(mutex);
    status.samples_lost = s.total_count;
  }
};

ReaderBase::ReaderBase(std::shared_ptr<ParticipantCore> core, fdds::Topic* topic,
                       std::string_view profile)
    : core_(std::move(core)), listener_(std::make_unique<Listener>()),
      topic_name_(topic->get_name()) {
  const std::string p(profile);
  fdds::DataReaderQos qos;
  if (core_->subscriber->get_datareader_qos_from_profile(p, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("topic '" + topic_name_ + "': no <data_reader> profile '" + p + "' in " +
                   core_->profile.path);
  }
  reader_ = core_->subscriber->create_datareader(topic, qos, listener_.get(),
                                                 fdds::StatusMask::all());
  if (reader_ == nullptr) {
    throw DdsError("create_datareader failed for topic '" + topic_name_ + "' with profile '" +
                   p + "' of " + core_->profile.path);
  }
}

ReaderBase::~ReaderBase() {
  core_->subscriber->delete_datareader(reader_);
}

bool ReaderBase::take_raw(void* sample, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    fdds::SampleInfo info;
    const ReturnCode_t rc = reader_->take_next_sample(sample, &info);
    if (rc == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;  // dispose / unregister notification: no sample
      last_source_time_ns_ = info.source_timestamp.to_ns();
      if (!accepted_names_.empty()) last_accepted_ = accepted_writer(&info);
      std::lock_guard<std::mutex> lock(listener_->mutex);
      ++listener_->status.samples_taken;
      return true;
    }
    if (rc != ReturnCode_t::RETCODE_NO_DATA) {
      throw DdsError("DataReader::take_next_sample failed on topic '" + topic_name_ +
                     "' (return code " + std::to_string(rc()) + ")");
    }
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    reader_->wait_for_unread_message(to_duration(deadline - now));
  }
}

bool ReaderBase::wait_for_writers(int n, std::chrono::nanoseconds timeout) const {
  std::unique_lock<std::mutex> lock(listener_->mutex);
  return listener_->matched_cv.wait_for(
      lock, timeout, [&] { return listener_->status.matched_writers >= n; });
}

std::vector<std::string> ReaderBase::matched_writer_names() const {
  std::vector<GuidPrefix> prefixes;
  {
    std::lock_guard<std::mutex> lock(listener_->mutex);
    for (const auto& g : listener_->matched) {
      GuidPrefix p{};
      std::memcpy(p.data(), g.guidPrefix.value, p.size());
      prefixes.push_back(p);
    }
  }
  std::vector<std::string> names;
  for (const auto& p : prefixes) names.push_back(core_->peers.name(p));
  return names;
}

ReaderStatus ReaderBase::status() const {
  std::lock_guard<std::mutex> lock(listener_->mutex);
  return listener_->status;
}

void ReaderBase::on_data(std::function<void()> callback) {
  std::lock_guard<std::mutex> lock(listener_->mutex);
  listener_->on_data = std::move(callback);
}

}  // namespace despin::dds::detail

namespace despin::dds::detail {

void ReaderBase::accept_writers_from(std::vector<std::string> names) { accepted_names_ = std::move(names); }

bool ReaderBase::accepted_writer(const void* sample_info) {
  const auto& info = *static_cast<const fdds::SampleInfo*>(sample_info);
  const auto writer = eprosima::fastrtps::rtps::iHandle2GUID(info.publication_handle);
  const auto name_of = [&](const eprosima::fastrtps::rtps::GUID_t& g) {
    GuidPrefix p{};
    std::memcpy(p.data(), g.guidPrefix.value, p.size());
    return core_->peers.name(p);
  };
  std::string name = name_of(writer);
  std::array<std::uint8_t, 16> writer_key{};
  std::memcpy(writer_key.data(), writer.guidPrefix.value, 12);
  std::memcpy(writer_key.data() + 12, writer.entityId.value, 4);
  if (name.empty() && !unnamed_writers_.count(writer_key)) {
    // Its participant's discovery may not have been reported yet: wait for it, once per writer
    // (a participant that sends no name, e.g. Cyclone's, stays unnamed).
    GuidPrefix p{};
    std::memcpy(p.data(), writer.guidPrefix.value, p.size());
    name = core_->peers.wait_name(p, std::chrono::milliseconds(500));
    if (name.empty()) unnamed_writers_.insert(writer_key);
  }
  last_writer_name_ = name;
  bool ok = std::find(accepted_names_.begin(), accepted_names_.end(), name) != accepted_names_.end();
  if (ok) {
    // The first live matched writer with this name is the one (a sample of a writer already
    // gone, or not yet reported matched, passes on its name alone).
    std::lock_guard<std::mutex> lock(listener_->mutex);
    for (const auto& g : listener_->matched) {
      if (name_of(g) != name) continue;
      ok = g == writer || std::find(listener_->matched.begin(), listener_->matched.end(), writer) ==
                              listener_->matched.end();
      break;
    }
  }
  return ok;
}

}  // namespace despin::dds::detail
