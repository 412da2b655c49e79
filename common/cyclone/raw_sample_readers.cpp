#include "cyclone/raw_sample_readers.hpp"

#include <dds/ddsi/ddsi_serdata.h>

#include <chrono>
#include <string>
#include <string_view>

namespace despin::ground {
namespace {
std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}
constexpr std::uint32_t kBatch = 64;
}  // namespace

RawSampleReaders::RawSampleReaders(dds_entity_t participant, std::vector<const CycloneTopic*> topics, Handler on_samples,
                                   std::chrono::milliseconds min_take_interval)
    : topics_(std::move(topics)), on_samples_(std::move(on_samples)), min_take_interval_(min_take_interval) {
  waitset_ = check(dds_create_waitset(participant), "dds_create_waitset");
  guard_ = check(dds_create_guardcondition(participant), "dds_create_guardcondition");
  check(dds_waitset_attach(waitset_, guard_, 0), "dds_waitset_attach(guard)");
  for (const CycloneTopic* t : topics_) {
    const std::string name(t->topic);
    const dds_entity_t topic =
        check(dds_create_topic(participant, t->descriptor, name.c_str(), nullptr, nullptr), "dds_create_topic " + name);
    dds_qos_t* q = reader_qos(*t);
    const dds_entity_t reader = dds_create_reader(participant, topic, q, nullptr);
    dds_delete_qos(q);
    check(reader, "dds_create_reader " + name);
    check(dds_set_status_mask(reader, DDS_DATA_AVAILABLE_STATUS), "dds_set_status_mask " + name);
    readers_.push_back(reader);
  }
  for (std::size_t i = 0; i < readers_.size(); ++i)
    check(dds_waitset_attach(waitset_, readers_[i], static_cast<dds_attach_t>(i + 1)), "dds_waitset_attach");
}


RawSampleReaders::~RawSampleReaders() { stop(); }

void RawSampleReaders::start() {
  if (!taker_.joinable()) taker_ = std::thread([this] { take_loop(); });
}

void RawSampleReaders::stop() {
  if (stop_.exchange(true)) return;
  dds_set_guardcondition(guard_, true);
  if (taker_.joinable()) taker_.join();
}

int RawSampleReaders::matched_writers(std::size_t i) const {
  dds_subscription_matched_status_t st{};
  if (i >= readers_.size() || dds_get_subscription_matched_status(readers_[i], &st) != 0) return 0;
  return static_cast<int>(st.current_count);
}

void RawSampleReaders::take_from(std::size_t i) {
  struct ddsi_serdata* buf[kBatch];
  dds_sample_info_t info[kBatch];
  while (true) {
    for (auto& b : buf) b = nullptr;
    const dds_return_t n = dds_takecdr(readers_[i], buf, kBatch, info, DDS_ANY_STATE);
    if (n <= 0) return;
    const std::uint64_t t = now_ns();
    std::vector<RawSample> batch;
    batch.reserve(static_cast<std::size_t>(n));
    for (dds_return_t k = 0; k < n; ++k) {
      if (info[k].valid_data) {
        const std::uint32_t size = ddsi_serdata_size(buf[k]);
        RawSample s{t, info[k].source_timestamp > 0 ? static_cast<std::uint64_t>(info[k].source_timestamp) : t,
                    std::vector<std::uint8_t>(size)};
        ddsi_serdata_to_ser(buf[k], 0, size, s.data.data());
        batch.push_back(std::move(s));
      }
      ddsi_serdata_unref(buf[k]);
    }
    if (!batch.empty()) on_samples_(i, std::move(batch));
    if (n < static_cast<dds_return_t>(kBatch)) return;
  }
}

void RawSampleReaders::take_loop() {
  std::vector<dds_attach_t> triggered(readers_.size() + 1);
  while (!stop_.load()) {
    const dds_return_t n = dds_waitset_wait(waitset_, triggered.data(), triggered.size(), DDS_MSECS(200));
    if (n < 0) break;
    const auto taken_at = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < readers_.size(); ++i) take_from(i);  // every reader: cheap, nothing waits long
    if (min_take_interval_.count() > 0 && !stop_.load()) std::this_thread::sleep_until(taken_at + min_take_interval_);
  }
  for (std::size_t i = 0; i < readers_.size(); ++i) take_from(i);
}

}  // namespace despin::ground
