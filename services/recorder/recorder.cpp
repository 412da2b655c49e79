#include "recorder.hpp"

#include <dds/ddsi/ddsi_serdata.h>

#include <stdexcept>

#include "mcap/despin_schemas.hpp"

namespace despin::ground {
namespace {
std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}
constexpr std::uint32_t kBatch = 64;
}  // namespace

Recorder::Recorder(mcap::MessageSink& sink, RecorderOptions options) : sink_(sink), opt_(std::move(options)) {
  const auto selected = select_topics(opt_.topics);
  participant_ = create_participant(opt_.security_dir, "despin-recorder");
  try {
    waitset_ = check(dds_create_waitset(participant_), "dds_create_waitset");
    guard_ = check(dds_create_guardcondition(participant_), "dds_create_guardcondition");
    check(dds_waitset_attach(waitset_, guard_, 0), "dds_waitset_attach(guard)");
    for (const CycloneTopic* t : selected) {
      Input in;
      in.topic = t;
      const std::string name(t->topic);
      const dds_entity_t topic = check(dds_create_topic(participant_, t->descriptor, name.c_str(), nullptr, nullptr),
                                       "dds_create_topic " + name);
      dds_qos_t* q = reader_qos(*t);
      in.reader = dds_create_reader(participant_, topic, q, nullptr);
      dds_delete_qos(q);
      check(in.reader, "dds_create_reader " + name);
      check(dds_set_status_mask(in.reader, DDS_DATA_AVAILABLE_STATUS), "dds_set_status_mask " + name);
      const std::uint16_t schema = sink_.add_schema(mcap::despin_schema(t->type));
      in.channel = sink_.add_channel(mcap::despin_channel(t->type, schema));
      counters_[name];
      input_of_channel_[in.channel] = inputs_.size();
      inputs_.push_back(in);
    }
    for (std::size_t i = 0; i < inputs_.size(); ++i)
      check(dds_waitset_attach(waitset_, inputs_[i].reader, static_cast<dds_attach_t>(i + 1)), "dds_waitset_attach");
  } catch (...) {
    dds_delete(participant_);
    throw;
  }
  sink_.flush();
  writer_ = std::thread([this] { write_loop(); });
  taker_ = std::thread([this] { take_loop(); });
}

Recorder::~Recorder() {
  try {
    stop();
  } catch (...) {
  }
}

void Recorder::take_from(Input& in) {
  struct ddsi_serdata* buf[kBatch];
  dds_sample_info_t info[kBatch];
  while (true) {
    for (auto& b : buf) b = nullptr;
    const dds_return_t n = dds_takecdr(in.reader, buf, kBatch, info, DDS_ANY_STATE);
    if (n <= 0) return;
    const std::uint64_t t = now_ns();
    std::vector<Sample> batch;
    batch.reserve(static_cast<std::size_t>(n));
    for (dds_return_t i = 0; i < n; ++i) {
      if (info[i].valid_data) {
        const std::uint32_t size = ddsi_serdata_size(buf[i]);
        Sample s{in.channel, t, info[i].source_timestamp > 0 ? static_cast<std::uint64_t>(info[i].source_timestamp) : t,
                 std::vector<std::uint8_t>(size)};
        ddsi_serdata_to_ser(buf[i], 0, size, s.data.data());
        batch.push_back(std::move(s));
      }
      ddsi_serdata_unref(buf[i]);
    }
    std::lock_guard lock(mu_);
    auto& c = counters_[std::string(in.topic->topic)];
    for (auto& s : batch) {
      ++c.received;
      if (queue_bytes_ + s.data.size() > opt_.max_queue_bytes) {
        ++c.dropped;
        continue;
      }
      queue_bytes_ += s.data.size();
      queue_.push_back(std::move(s));
    }
    cv_.notify_one();
    if (n < static_cast<dds_return_t>(kBatch)) return;
  }
}

void Recorder::take_loop() {
  std::vector<dds_attach_t> triggered(inputs_.size() + 1);
  while (!stop_taking_.load()) {
    const dds_return_t n = dds_waitset_wait(waitset_, triggered.data(), triggered.size(), DDS_MSECS(200));
    if (n < 0) break;
    for (auto& in : inputs_) take_from(in);   // every reader: cheap, and nothing waits long
  }
  for (auto& in : inputs_) take_from(in);
  std::lock_guard lock(mu_);
  taking_done_ = true;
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

void Recorder::stop() {
  if (stopped_) return;
  stopped_ = true;
  stop_taking_.store(true);
  dds_set_guardcondition(guard_, true);
  if (taker_.joinable()) taker_.join();
  if (writer_.joinable()) writer_.join();
  dds_delete(participant_);
  if (!error_.empty()) throw std::runtime_error("recorder: writing the recording failed: " + error_);
}

bool Recorder::wait_for_writers(const std::string& topic, int n, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (const auto& in : inputs_) {
    if (in.topic->topic != topic) continue;
    while (true) {
      dds_subscription_matched_status_t st{};
      if (dds_get_subscription_matched_status(in.reader, &st) == 0 && static_cast<int>(st.current_count) >= n) return true;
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
