#include "replay.hpp"

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "cyclone/cyclone_topics.hpp"
#include "cyclone/discovery_nudger.hpp"
#include "despin.h"  // idlc output: despin_ServiceStatus of the live-run probe

namespace despin::ground {
namespace {

struct Output {
  const CycloneTopic* topic = nullptr;
  dds_entity_t writer = 0;
  const struct ddsi_sertype* sertype = nullptr;
};

struct Item {
  std::size_t output;
  std::uint64_t log_time_ns;
  mcap::Bytes data;
};

// Cyclone 0.10 has no public call returning a topic's sertype, which
// ddsi_serdata_from_ser_iov needs. A sample written on a private partition of this
// participant and taken back (local delivery, never matched by another process's
// default-partition readers) carries it: serdata->type.
const struct ddsi_sertype* probe_sertype(dds_entity_t participant, dds_entity_t topic, const CycloneTopic& t) {
  const std::string partition = "despin-replay-probe-" + std::to_string(::getpid());
  dds_qos_t* pq = dds_create_qos();
  dds_qset_partition1(pq, partition.c_str());
  const dds_entity_t pub = check(dds_create_publisher(participant, pq, nullptr), "probe publisher");
  const dds_entity_t sub = check(dds_create_subscriber(participant, pq, nullptr), "probe subscriber");
  dds_delete_qos(pq);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  const dds_entity_t rd = check(dds_create_reader(sub, topic, q, nullptr), "probe reader");
  const dds_entity_t wr = check(dds_create_writer(pub, topic, q, nullptr), "probe writer");
  dds_delete_qos(q);
  // A zeroed sample: null strings serialize as empty strings, sequences as empty.
  std::vector<std::uint8_t> sample(t.descriptor->m_size + 64, 0);
  check(dds_write(wr, sample.data()), "probe write " + std::string(t.topic));
  const struct ddsi_sertype* type = nullptr;
  for (int i = 0; i < 200 && !type; ++i) {
    struct ddsi_serdata* sd = nullptr;
    dds_sample_info_t info;
    if (dds_takecdr(rd, &sd, 1, &info, DDS_ANY_STATE) == 1) {
      type = sd->type;   // owned by the topic, alive as long as the participant
      ddsi_serdata_unref(sd);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  dds_delete(wr);
  dds_delete(rd);
  dds_delete(pub);
  dds_delete(sub);
  if (!type) throw std::runtime_error("replay: could not obtain the Cyclone sertype of " + std::string(t.topic));
  return type;
}

// A live run is on the domain when a service (not the recorder) beats a heartbeat that is not
// STOPPING or FAILED (ServiceStatus is latched and beaten at 4 Hz): "despin-twin RUNNING for <target>".
std::string live_run_on_domain(dds_entity_t participant, double listen_s) {
  const CycloneTopic* status = nullptr;
  for (const auto* t : select_topics(""))
    if (std::string(t->topic) == "despin_ServiceStatus") status = t;
  if (!status) return {};
  const dds_entity_t topic = check(dds_create_topic(participant, status->descriptor, std::string(status->topic).c_str(), nullptr, nullptr),
                                   "dds_create_topic despin_ServiceStatus");
  dds_qos_t* q = reader_qos(*status);
  const dds_entity_t rd = check(dds_create_reader(participant, topic, q, nullptr), "live-run probe reader");
  dds_delete_qos(q);
  static const char* const kState[] = {"STARTING", "READY", "RUNNING", "PAUSED", "STOPPING", "FAILED"};
  std::string found;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(listen_s);
  while (found.empty() && std::chrono::steady_clock::now() < end) {
    void* samples[8] = {nullptr};
    dds_sample_info_t infos[8];
    const int n = dds_take(rd, samples, infos, 8, 8);
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* st = static_cast<const despin_ServiceStatus*>(samples[i]);
      if (st->state == despin_SERVICE_STOPPING || st->state == despin_SERVICE_FAILED) continue;
      // The recorder beats too (its drops, for the console's alarms), but a recording alone
      // is no run to protect: recording a replay is what a replay is for.
      if (st->service_name && std::strcmp(st->service_name, "despin-recorder") == 0) continue;
      found = std::string(st->service_name ? st->service_name : "?") + " " +
              (st->state >= 0 && st->state < 6 ? kState[st->state] : "?") + " for target '" +
              (st->target_id ? st->target_id : "") + "'";
    }
    if (n > 0) dds_return_loan(rd, samples, n);
    if (found.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  dds_delete(rd);
  return found;
}

}  // namespace

ReplayReport replay(const mcap::Reader& rec, const ReplayOptions& opt) {
  if (!(opt.rate > 0) || !std::isfinite(opt.rate))
    throw std::invalid_argument("--rate " + std::to_string(opt.rate) + ": must be a finite number > 0");
  if (opt.start_s < 0 || !(opt.end_s > opt.start_s))
    throw std::invalid_argument("--start/--end: need 0 <= start < end (got " + std::to_string(opt.start_s) + ", " +
                                std::to_string(opt.end_s) + ")");
  const auto selected = select_topics(opt.topics);
  ReplayReport rep;

  // Channels of the file that are replayed.
  std::map<std::uint16_t, std::size_t> output_of_channel;
  std::vector<Output> outputs;
  for (const auto& [id, ch] : rec.channels()) {
    const CycloneTopic* t = nullptr;
    for (auto* s : selected)
      if (s->topic == ch.topic) t = s;
    if (!t || ch.message_encoding != "cdr") continue;
    std::size_t idx = outputs.size();
    for (std::size_t i = 0; i < outputs.size(); ++i)
      if (outputs[i].topic == t) idx = i;
    if (idx == outputs.size()) outputs.push_back(Output{t, 0, nullptr});
    output_of_channel[id] = idx;
  }

  std::vector<Item> items;
  std::uint64_t t0 = 0;
  bool have_t0 = false;
  rec.for_each_message([&](const mcap::Channel&, const mcap::Message& m) {
    if (!have_t0 || m.log_time_ns < t0) t0 = m.log_time_ns;
    have_t0 = true;
  });
  rec.for_each_message([&](const mcap::Channel& c, const mcap::Message& m) {
    auto it = output_of_channel.find(c.id);
    if (it == output_of_channel.end()) {
      ++rep.skipped_foreign;
      return;
    }
    const double rel = static_cast<double>(m.log_time_ns - t0) * 1e-9;
    if (rel < opt.start_s || rel > opt.end_s) return;
    items.push_back(Item{it->second, m.log_time_ns, m.data});
  });
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.log_time_ns < b.log_time_ns; });
  if (items.empty()) return rep;

  const dds_entity_t participant = create_participant(opt.security_dir, "despin-replay");
  std::optional<DiscoveryNudger> nudger;  // its announcements (cyclone/discovery_nudger.hpp)
  try {
    nudger.emplace(participant);
    if (opt.partition.empty()) {
      const std::string live = live_run_on_domain(participant, opt.live_probe_s);
      if (!live.empty())
        throw std::runtime_error("a live run is on this domain (" + live +
                                 "): --live replay refused, a replay must never drive a live run (without --live it "
                                 "publishes on partition 'despin-replay', which no service reads)");
    }
    dds_qos_t* pq = dds_create_qos();
    if (!opt.partition.empty()) dds_qset_partition1(pq, opt.partition.c_str());
    const dds_entity_t publisher = check(dds_create_publisher(participant, pq, nullptr), "replay publisher");
    dds_delete_qos(pq);
    for (auto& o : outputs) {
      const std::string name(o.topic->topic);
      const dds_entity_t topic = check(dds_create_topic(participant, o.topic->descriptor, name.c_str(), nullptr, nullptr),
                                       "dds_create_topic " + name);
      o.sertype = probe_sertype(participant, topic, *o.topic);
      dds_qos_t* q = writer_qos(*o.topic);
      o.writer = dds_create_writer(publisher, topic, q, nullptr);
      dds_delete_qos(q);
      check(o.writer, "dds_create_writer " + name);
    }
    if (opt.wait_for_readers > 0) {
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(opt.wait_timeout_s);
      for (const auto& o : outputs) {
        while (true) {
          dds_publication_matched_status_t st{};
          check(dds_get_publication_matched_status(o.writer, &st), "dds_get_publication_matched_status");
          if (static_cast<int>(st.current_count) >= opt.wait_for_readers) break;
          if (std::chrono::steady_clock::now() > deadline)
            throw std::runtime_error("replay: " + std::string(o.topic->topic) + ": " + std::to_string(st.current_count) +
                                     " readers matched after " + std::to_string(opt.wait_timeout_s) + " s, wanted " +
                                     std::to_string(opt.wait_for_readers));
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
      }
    }

    const std::uint64_t first = items.front().log_time_ns;
    do {
      const auto wall0 = std::chrono::steady_clock::now();
      for (const Item& it : items) {
        if (opt.stop && opt.stop->load()) break;
        if (!opt.as_fast_as_possible) {
          const double dt = static_cast<double>(it.log_time_ns - first) * 1e-9 / opt.rate;
          std::this_thread::sleep_until(wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                    std::chrono::duration<double>(dt)));
        }
        const Output& o = outputs[it.output];
        ddsrt_iovec_t iov;
        iov.iov_base = const_cast<std::uint8_t*>(it.data.data());
        iov.iov_len = static_cast<ddsrt_iov_len_t>(it.data.size());
        struct ddsi_serdata* sd = ddsi_serdata_from_ser_iov(o.sertype, SDK_DATA, 1, &iov, it.data.size());
        if (!sd) throw std::runtime_error("replay: " + std::string(o.topic->topic) + ": recorded payload is not valid CDR");
        check(dds_writecdr(o.writer, sd), "dds_writecdr " + std::string(o.topic->topic));
        ++rep.published;
        // As fast as possible, but no faster than reliable keep-last readers (history
        // 64 per instance on the pulse-cycle topics) can take: every 32 samples of a
        // writer, wait for their acknowledgments.
        if (++rep.per_topic[std::string(o.topic->topic)] % 32 == 0 && opt.as_fast_as_possible)
          dds_wait_for_acks(o.writer, DDS_SECS(5));
      }
      ++rep.loops;
    } while (opt.loop && !(opt.stop && opt.stop->load()));
    // Reliable delivery of the tail before the participant goes away.
    for (const auto& o : outputs) dds_wait_for_acks(o.writer, DDS_SECS(5));
  } catch (...) {
    nudger.reset();
    dds_delete(participant);
    throw;
  }
  nudger.reset();
  dds_delete(participant);
  return rep;
}

}  // namespace despin::ground
