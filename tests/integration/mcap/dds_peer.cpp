// The onboard side (Fast DDS, common/dds helpers) of the ground-segment tests, and the
// byte-level comparison of two recordings.
//   dds_peer publish N REF.mcap     publish N TwinState + N PulseResult (lockstep: each
//                                   pair acknowledged), 1 ScenarioAnnouncement and 3
//                                   MeritMaps; REF.mcap holds the exact payloads sent
//                                   (PubSubType::serialize), for byte comparison.
//   dds_peer subscribe N SECONDS OUT.mcap
//                                   receive TwinState and PulseResult until N of each or
//                                   the timeout; OUT.mcap holds them re-serialized.
//   dds_peer span FILE.mcap         log-time span of a recording in seconds
//   dds_peer compare A.mcap B.mcap [--prefix] [--padded]
//                                   same topics, same messages in the same order, payload
//                                   byte for byte (--prefix: B may end early, and only
//                                   B's messages are compared; --padded: B's payload may
//                                   carry the zero bytes RTPS adds to reach a multiple of
//                                   4: Fast DDS serializes 205 bytes and sends 208;
//                                   --subset: only A's topics are compared).
#include <fastdds/rtps/common/SerializedPayload.h>

#include <chrono>
#include <cstdio>
#include <algorithm>
#include <cstring>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/topics.hpp"
#include "dds/writer.hpp"
#include "mcap/despin_schemas.hpp"
#include "mcap/reader.hpp"
#include "mcap/writer.hpp"

using namespace std::chrono_literals;
namespace mc = despin::mcap;

namespace {

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

// Records the Fast DDS serialization of samples, one channel per topic.
class Reference {
 public:
  explicit Reference(const std::string& path) : w_(path) {}
  template <class T>
  void add(const T& sample, std::string_view type) {
    typename despin::dds::TopicTraits<T>::PubSubType ts;
    T copy = sample;
    eprosima::fastrtps::rtps::SerializedPayload_t payload(ts.getSerializedSizeProvider(&copy)());
    if (!ts.serialize(&copy, &payload)) throw std::runtime_error("serialize failed");
    auto it = channel_.find(std::string(type));
    if (it == channel_.end()) {
      const auto s = w_.add_schema(mc::despin_schema(type));
      it = channel_.emplace(std::string(type), w_.add_channel(mc::despin_channel(type, s))).first;
    }
    const std::uint64_t t = now_ns();
    w_.write(mc::MessageRef{it->second, seq_[it->second]++, t, t,
                            std::span<const std::uint8_t>(payload.data, payload.length)});
  }
  void close() { w_.close(); }

 private:
  mc::Writer w_;
  std::map<std::string, std::uint16_t> channel_;
  std::map<std::uint16_t, std::uint32_t> seq_;
};

// The topic of a type, as the topology names it (both vendors use the same name).
std::string topic(std::string_view type) { return mc::despin_channel(type, 0).topic; }

despin::TwinState twin(std::uint64_t k) {
  despin::TwinState s;
  s.seq(k);
  s.t_s(k * 1e-3);
  s.target_id("DMSP-5D2-F13");
  s.q_BN_wxyz({1.0, -0.0, 1e-310, 0.5 + k});
  s.omega_BN_B_rad_s({0.1, -0.2, 1.0 / (k + 3)});
  s.L_N_kgm2_s({k * 1.5, 2.0, 3.0});
  s.rotational_energy_J(12.5 / (k + 1));
  s.coupling_scale(1.0);
  s.pulses_applied(k);
  s.hold(k % 7 == 0);
  s.capture_reached(false);
  s.end_of_run(false);
  return s;
}

despin::PulseResult pulse(std::uint64_t k) {
  despin::PulseResult p;
  p.seq(k);
  p.t_s(k * 1e-3);
  p.target_id("DMSP-5D2-F13");
  p.delta_L_B_kgm2_s({1e-6 * k, -2e-6, 3e-6});
  p.energy_fired_J(100.0);
  p.energy_on_target_J(60.0 + k % 10);
  p.hits(static_cast<std::int32_t>(1000 + k));
  p.held(k % 5 == 0);
  return p;
}

int publish(std::uint64_t n, const std::string& ref_path) {
  despin::dds::ParticipantOptions po;
  po.name = "mcap-test-publisher";
  despin::dds::Participant part(po);
  despin::dds::Writer<despin::TwinState> tw(part, topic("TwinState"));
  despin::dds::Writer<despin::PulseResult> pw(part, topic("PulseResult"));
  despin::dds::Writer<despin::ScenarioAnnouncement> aw(part, topic("ScenarioAnnouncement"));
  despin::dds::Writer<despin::MeritMap> mw(part, topic("MeritMap"));
  if (!tw.wait_for_readers(1, 30s) || !pw.wait_for_readers(1, 30s) || !aw.wait_for_readers(1, 30s) ||
      !mw.wait_for_readers(1, 30s)) {
    std::fprintf(stderr, "dds_peer: no reader matched within 30 s\n");
    return 2;
  }
  Reference ref(ref_path);
  despin::ScenarioAnnouncement a;
  a.seq(1);
  a.target_id("DMSP-5D2-F13");
  a.scenario_text(std::string(5000, 'x') + "\nname: \"mcap test\"\n");
  a.scenario_hash(0x0123456789abcdefull);
  aw.write(a);
  ref.add(a, "ScenarioAnnouncement");
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto s = twin(k);
    const auto p = pulse(k);
    tw.write(s);
    pw.write(p);
    ref.add(s, "TwinState");
    ref.add(p, "PulseResult");
    if (k % 3 == 0) {
      despin::MeritMap m;
      m.seq(k);
      m.target_id("DMSP-5D2-F13");
      m.n(8);
      m.merit(std::vector<float>(64, 0.25f + k));
      m.valid(std::vector<std::uint8_t>(64, 1));
      if (k < 9) {
        mw.write(m);   // keep-last 2: acknowledged before the next one
        if (!mw.wait_for_acknowledgments(10s)) return 3;
        ref.add(m, "MeritMap");
      }
    }
    // Keep-last 64 history: waiting for acknowledgments every 50 samples means no sample
    // can be replaced before the recorder has it. (Cyclone acknowledges on the writer's
    // heartbeat, every few seconds by default, so waiting per sample would be slow.)
    if ((k % 50 == 49 || k + 1 == n) && (!tw.wait_for_acknowledgments(10s) || !pw.wait_for_acknowledgments(10s))) {
      std::fprintf(stderr, "dds_peer: sample %llu not acknowledged\n", (unsigned long long)k);
      return 3;
    }
  }
  ref.close();
  const bool announced = aw.wait_for_acknowledgments(5s);
  if (!announced) std::fprintf(stderr, "dds_peer: ScenarioAnnouncement not acknowledged within 5 s\n");
  std::printf("{\"published\":%llu,\"announcement_acked\":%s}\n", (unsigned long long)n, announced ? "true" : "false");
  std::fflush(stdout);
  return 0;
}

int subscribe(std::uint64_t n, double seconds, const std::string& out_path) {
  despin::dds::ParticipantOptions po;
  po.name = "mcap-test-subscriber";
  despin::dds::Participant part(po);
  despin::dds::Reader<despin::TwinState> tr(part, topic("TwinState"));
  despin::dds::Reader<despin::PulseResult> pr(part, topic("PulseResult"));
  Reference out(out_path);
  std::uint64_t nt = 0, np = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::fprintf(stderr, "dds_peer: subscribed\n");
  while ((nt < n || np < n) && std::chrono::steady_clock::now() < deadline) {
    bool any = false;
    while (auto s = tr.take()) { out.add(*s, "TwinState"); ++nt; any = true; }
    while (auto p = pr.take()) { out.add(*p, "PulseResult"); ++np; any = true; }
    if (!any) std::this_thread::sleep_for(2ms);
  }
  out.close();
  std::printf("{\"TwinState\":%llu,\"PulseResult\":%llu}\n", (unsigned long long)nt, (unsigned long long)np);
  return nt == n && np == n ? 0 : 4;
}

// Equal, or (padded) b is a followed by the RTPS padding: zeros up to a multiple of 4.
bool same_payload(const mc::Bytes& a, const mc::Bytes& b, bool padded, std::uint64_t& pads) {
  if (a == b) return true;
  if (!padded || b.size() < a.size() || b.size() % 4 != 0 || b.size() - a.size() >= 4) return false;
  if (!std::equal(a.begin(), a.end(), b.begin())) return false;
  for (std::size_t i = a.size(); i < b.size(); ++i)
    if (b[i] != 0) return false;
  ++pads;
  return true;
}

int compare(const std::string& a_path, const std::string& b_path, bool prefix, bool padded, bool subset) {
  const mc::Reader a = mc::Reader::open(a_path), b = mc::Reader::open(b_path);
  a.verify();
  b.verify();
  // The DDS samples (cdr channels) only: the recorder's derived Foxglove channels (json,
  // docs/console.md) are made from them at recording time, so they are no part of what was
  // published and carry the recorder's own times.
  std::map<std::string, std::vector<mc::Bytes>> pa, pb;
  a.for_each_message([&](const mc::Channel& c, const mc::Message& m) {
    if (c.message_encoding == "cdr") pa[c.topic].push_back(m.data);
  });
  b.for_each_message([&](const mc::Channel& c, const mc::Message& m) {
    if (c.message_encoding == "cdr") pb[c.topic].push_back(m.data);
  });
  std::uint64_t compared = 0, pads = 0;
  for (const auto& [topic, want] : pa) {
    const auto& got = pb[topic];
    if (!prefix && got.size() != want.size()) {
      std::fprintf(stderr, "compare: %s: %zu messages in %s, %zu in %s\n", topic.c_str(), want.size(), a_path.c_str(),
                   got.size(), b_path.c_str());
      return 5;
    }
    if (got.size() > want.size()) {
      std::fprintf(stderr, "compare: %s: %s has more messages than %s\n", topic.c_str(), b_path.c_str(), a_path.c_str());
      return 5;
    }
    for (std::size_t i = 0; i < got.size(); ++i) {
      if (!same_payload(want[i], got[i], padded, pads)) {
        std::fprintf(stderr, "compare: %s message %zu differs (%zu vs %zu bytes)\n", topic.c_str(), i, want[i].size(),
                     got[i].size());
        return 6;
      }
      ++compared;
    }
  }
  for (const auto& [topic, got] : pb)
    if (!subset && !pa.count(topic) && !got.empty()) {
      std::fprintf(stderr, "compare: %s only in %s\n", topic.c_str(), b_path.c_str());
      return 5;
    }
  std::printf("{\"identical_messages\":%llu,\"rtps_padded\":%llu}\n", (unsigned long long)compared,
              (unsigned long long)pads);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "publish" && argc == 4) return publish(std::stoull(argv[2]), argv[3]);
    if (cmd == "subscribe" && argc == 5) return subscribe(std::stoull(argv[2]), std::stod(argv[3]), argv[4]);
    if (cmd == "compare" && argc >= 4) {
      bool prefix = false, padded = false, subset = false;
      for (int i = 4; i < argc; ++i) {
        if (std::strcmp(argv[i], "--prefix") == 0) prefix = true;
        else if (std::strcmp(argv[i], "--padded") == 0) padded = true;
        else if (std::strcmp(argv[i], "--subset") == 0) subset = true;
        else throw std::invalid_argument(std::string("compare: unknown flag ") + argv[i]);
      }
      return compare(argv[2], argv[3], prefix, padded, subset);
    }
    if (cmd == "span" && argc == 3) {   // log-time span of a recording [s]
      const mc::Reader r = mc::Reader::open(argv[2]);
      const auto& st = *r.statistics();
      std::printf("%.6f\n", static_cast<double>(st.message_end_time - st.message_start_time) * 1e-9);
      return 0;
    }
    std::fprintf(stderr, "usage: dds_peer publish N REF.mcap | subscribe N SECONDS OUT.mcap | compare A B [--prefix]\n");
    return 64;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_peer: %s\n", e.what());
    return 1;
  }
}
