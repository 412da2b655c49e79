// The Recorder core over Cyclone DDS in one process, into sinks that need no disk:
// every sample arrives with its exact CDR bytes and source time; a bounded queue drops
// and counts, never blocks or grows.
#include <gtest/gtest.h>

#include <dds/dds.h>

#include <chrono>
#include <condition_variable>
#include <cstring>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <thread>

#include "despin.h"   // Cyclone (idlc) types
#include "mcap/reader.hpp"
#include "mcap/writer.hpp"
#include "recorder.hpp"

using namespace std::chrono_literals;
using despin::ground::Recorder;
using despin::ground::RecorderOptions;
namespace mc = despin::mcap;

namespace {

void loopback_domain(int domain) {
  ::setenv("DESPIN_DOMAIN_ID", std::to_string(domain).c_str(), 1);
  ::setenv("CYCLONEDDS_URI", "file://" DESPIN_SOURCE_DIR "/deploy/dds/cyclonedds-loopback.xml", 1);
}

// A Cyclone writer of TwinState in its own participant.
struct TwinPublisher {
  dds_entity_t pp, topic, wr;
  TwinPublisher() {
    pp = dds_create_participant(static_cast<dds_domainid_t>(std::atoi(std::getenv("DESPIN_DOMAIN_ID"))), nullptr, nullptr);
    topic = dds_create_topic(pp, &despin_TwinState_desc, "despin_TwinState", nullptr, nullptr);
    dds_qos_t* q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
    // Transient-local like every onboard writer (deploy/dds): the recorder's readers ask for it.
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
    wr = dds_create_writer(pp, topic, q, nullptr);
    dds_delete_qos(q);
  }
  ~TwinPublisher() { dds_delete(pp); }
  bool wait_matched() const {
    for (int i = 0; i < 500; ++i) {
      dds_publication_matched_status_t st;
      dds_get_publication_matched_status(wr, &st);
      if (st.current_count > 0) return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }
  void write(std::uint64_t k, dds_time_t source_time) {
    despin_TwinState s{};
    s.seq = k;
    s.t_s = 0.001 * k;
    s.target_id = const_cast<char*>("T");
    s.q_BN_wxyz[0] = 1.0;
    s.omega_BN_B_rad_s[2] = -0.0;
    s.pulses_applied = k;
    ASSERT_EQ(dds_write_ts(wr, &s, source_time), DDS_RETCODE_OK);
  }
};

// A sink that holds every message until released: fills the recorder's queue.
class GateSink : public mc::CountingSink {
 public:
  void write(const mc::MessageRef& m) override {
    std::unique_lock l(mu_);
    cv_.wait(l, [&] { return open_; });
    mc::CountingSink::write(m);
  }
  void open() {
    std::lock_guard l(mu_);
    open_ = true;
    cv_.notify_all();
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  bool open_ = false;
};

}  // namespace

TEST(Recorder, RecordsEverySampleWithItsCdrBytesAndSourceTime) {
  loopback_domain(185);
  auto sink = std::make_unique<mc::MemorySink>();
  mc::MemorySink* mem = sink.get();
  mc::Writer writer(std::move(sink), mc::WriterOptions{});
  const dds_time_t t_src = DDS_SECS(1'700'000'000);
  std::uint64_t last_log_ns = 0;
  {
    RecorderOptions o;
    o.topics = "despin_TwinState";
    Recorder rec(writer, o);
    TwinPublisher pub;
    ASSERT_TRUE(pub.wait_matched());
    ASSERT_TRUE(rec.wait_for_writers("despin_TwinState", 1, 5s));
    for (std::uint64_t k = 0; k < 500; ++k) pub.write(k, t_src + static_cast<dds_time_t>(k) * DDS_MSECS(1));
    ASSERT_EQ(dds_wait_for_acks(pub.wr, DDS_SECS(10)), DDS_RETCODE_OK);
    std::this_thread::sleep_for(200ms);
    rec.stop();
    const auto c = rec.counters().at("despin_TwinState");
    EXPECT_EQ(c.received, 500u);
    EXPECT_EQ(c.written, 500u);
    EXPECT_EQ(c.dropped, 0u);
  }
  writer.close();
  mc::Reader r(mem->bytes());
  EXPECT_EQ(r.verify().messages, 1000u);  // each TwinState and its derived FrameTransform
  std::uint64_t k = 0, frames = 0;
  r.for_each_message([&](const mc::Channel& ch, const mc::Message& m) {
    if (ch.topic == "/despin/tf") {  // the derived channel (recorded_derived.hpp): q_BN of the same sample
      EXPECT_EQ(ch.message_encoding, "json");
      const std::string json(m.data.begin(), m.data.end());
      EXPECT_NE(json.find("\"rotation\":{\"x\":0,\"y\":0,\"z\":0,\"w\":1}"), std::string::npos) << json;
      EXPECT_EQ(m.log_time_ns, last_log_ns);
      EXPECT_EQ(m.sequence, frames++);
      return;
    }
    EXPECT_EQ(ch.topic, "despin_TwinState");
    last_log_ns = m.log_time_ns;
    // XCDR1 little endian: encapsulation 00 01 00 00, then seq (u64) and t_s (f64).
    ASSERT_GE(m.data.size(), 20u);
    EXPECT_EQ(m.data[0], 0x00);
    EXPECT_EQ(m.data[1], 0x01);
    std::uint64_t seq = 0;
    std::memcpy(&seq, m.data.data() + 4, 8);
    EXPECT_EQ(seq, k);
    EXPECT_EQ(m.publish_time_ns, static_cast<std::uint64_t>(t_src + static_cast<dds_time_t>(k) * DDS_MSECS(1)));
    EXPECT_GE(m.log_time_ns, m.publish_time_ns);   // received after it was stamped (source time in the past)
    EXPECT_EQ(m.sequence, k);
    ++k;
  });
  EXPECT_EQ(k, 500u);
  EXPECT_EQ(frames, 500u);
}

TEST(Recorder, FullQueueDropsAndCountsEverySampleItCannotHold) {
  loopback_domain(186);
  GateSink sink;
  RecorderOptions o;
  o.topics = "despin_TwinState";
  o.max_queue_bytes = 10 * 1024;   // about 100 TwinState samples of ~100 bytes
  o.derived_channels = false;      // counts the raw samples alone
  Recorder rec(sink, o);
  TwinPublisher pub;
  ASSERT_TRUE(pub.wait_matched());
  ASSERT_TRUE(rec.wait_for_writers("despin_TwinState", 1, 5s));
  const int n = 1000;
  for (int k = 0; k < n; ++k) pub.write(static_cast<std::uint64_t>(k), dds_time());
  ASSERT_EQ(dds_wait_for_acks(pub.wr, DDS_SECS(10)), DDS_RETCODE_OK);
  std::this_thread::sleep_for(300ms);
  sink.open();
  rec.stop();
  const auto c = rec.counters().at("despin_TwinState");
  EXPECT_EQ(c.received, static_cast<std::uint64_t>(n));
  EXPECT_EQ(c.written + c.dropped, c.received);   // nothing silent
  EXPECT_EQ(sink.messages(), c.written);
  EXPECT_GT(c.dropped, 0u);
  // The queue held at most its bound: one batch in the writer plus max_queue_bytes.
  EXPECT_LT(c.written, 300u);
  EXPECT_EQ(rec.dropped(), c.dropped);
}

TEST(Recorder, UnknownTopicIsRefusedWithTheAllowedList) {
  mc::CountingSink sink;
  RecorderOptions o;
  o.topics = "despin.TwinState";
  try {
    Recorder rec(sink, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("despin_TwinState"), std::string::npos) << e.what();
  }
}

// DESPIN_PARTICIPANT_INDEX_MAX (cyclone/participant_index_env.hpp): parsed with its range, and
// appended to CYCLONEDDS_URI after the profile (Cyclone reads the list in order, the last
// setting wins over the profile's MaxAutoParticipantIndex 30), once per process.
TEST(GroundParticipant, TheParticipantIndexBoundIsCheckedAndWinsOverTheProfile) {
  namespace g = despin::ground;
  ::unsetenv(g::kParticipantIndexMaxEnv);
  EXPECT_EQ(g::participant_index_max_from_env(), -1);
  ::setenv(g::kParticipantIndexMaxEnv, "62", 1);
  EXPECT_EQ(g::participant_index_max_from_env(), 62);
  for (const char* bad : {"63", "-1", "7x", "1e3"}) {
    ::setenv(g::kParticipantIndexMaxEnv, bad, 1);
    try {
      g::participant_index_max_from_env();
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("allowed range 0..62"), std::string::npos) << e.what();
    }
  }
  loopback_domain(181);  // no other test of the suite uses it
  ::setenv(g::kParticipantIndexMaxEnv, "4", 1);
  const std::string bound = "<Discovery><MaxAutoParticipantIndex>4</MaxAutoParticipantIndex></Discovery>";
  for (int i = 0; i < 2; ++i) {
    const dds_entity_t pp = g::create_participant();
    ASSERT_GT(pp, 0);
    dds_delete(pp);
    const std::string uri = std::getenv("CYCLONEDDS_URI");
    const std::string profile = "file://" DESPIN_SOURCE_DIR "/deploy/dds/cyclonedds-loopback.xml";
    ASSERT_NE(uri.find(profile), std::string::npos) << uri;
    EXPECT_EQ(uri.find(bound), uri.size() - bound.size()) << uri;  // last, after the profile
    EXPECT_EQ(uri.find(bound), uri.rfind(bound)) << uri;           // once, however many participants
  }
  ::unsetenv(g::kParticipantIndexMaxEnv);
}

// The nudger tests' ground participant, on a domain of their own (181), and its nudger, after
// 200 ms in which no other participant appeared. The nudger is deleted first.
struct NudgedGround {
  dds_entity_t ground = 0;
  std::optional<despin::ground::DiscoveryNudger> nudger;
  NudgedGround() {
    loopback_domain(181);
    ground = despin::ground::create_participant();
    if (ground <= 0) return;
    nudger.emplace(ground);
    std::this_thread::sleep_for(200ms);
  }
  ~NudgedGround() {
    nudger.reset();
    if (ground > 0) dds_delete(ground);
  }
};

// DiscoveryNudger (cyclone/discovery_nudger.hpp): a participant seen for the first time gets the
// ground participant's announcement again at 20, 40, ..., 1 280 ms (kNudges of them; due times
// that a late wake-up finds passed share one), each a new USER_DATA value that the newcomer
// sees, and then no more: a participant already seen gets none.
TEST(GroundParticipant, ANewcomerGetsTheAnnouncementsOfTheNudgeSchedule) {
  namespace g = despin::ground;
  NudgedGround n;
  ASSERT_TRUE(n.nudger);
  {
    g::DiscoveryNudger& nudger = *n.nudger;
    EXPECT_EQ(nudger.participants_seen(), 0u);  // only our own participant so far
    EXPECT_EQ(nudger.announcements(), 0u);
    const auto t0 = std::chrono::steady_clock::now();
    const dds_entity_t newcomer = dds_create_participant(181, nullptr, nullptr);
    ASSERT_GT(newcomer, 0);
    const dds_entity_t seen = dds_create_reader(newcomer, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr);
    const auto last_due = g::kFirstNudge * (1 << (g::kNudges - 1));  // 1.28 s
    std::this_thread::sleep_for(last_due + 400ms);
    const std::uint64_t made = nudger.announcements();
    EXPECT_EQ(nudger.participants_seen(), 1u);
    EXPECT_GE(made, 3u);  // 7 when the thread wakes on time; fewer only if a late wake-up finds several due
    EXPECT_LE(made, static_cast<std::uint64_t>(g::kNudges));
    EXPECT_GE(nudger.last_announcement() - t0, last_due - 10ms);  // the schedule's last one was made
    std::this_thread::sleep_for(500ms);
    EXPECT_EQ(nudger.announcements(), made);  // and then no more
    // The newcomer sees the ground participant's latest USER_DATA.
    void* samples[8] = {};
    dds_sample_info_t infos[8];
    const int n = dds_read(seen, samples, infos, 8, 8);
    std::string last;
    for (int i = 0; i < n; ++i) {
      void* ud = nullptr;
      size_t size = 0;
      const auto* p = static_cast<const dds_builtintopic_participant_t*>(samples[i]);
      if (infos[i].valid_data && dds_qget_userdata(p->qos, &ud, &size) && size > 0)
        last = std::string(static_cast<const char*>(ud), size);
      dds_free(ud);
    }
    if (n > 0) dds_return_loan(seen, samples, n);
    EXPECT_EQ(last, "despin announce " + std::to_string(made));
    dds_delete(newcomer);
  }
}

// A newcomer whose endpoints have arrived has heard the ground participant (it announces them to
// us only once it knows us), so its schedule ends there: announcing on could only reach the
// next newcomer before Cyclone has processed it, which then loses its endpoint announcements
// for a second (discovery_nudger.hpp). The property: no announcement after the answer, up to
// the end of the schedule it would have had.
TEST(GroundParticipant, ANewcomerWhoseEndpointsArriveGetsNoMoreAnnouncements) {
  namespace g = despin::ground;
  NudgedGround n;
  ASSERT_TRUE(n.nudger);
  {
    g::DiscoveryNudger& nudger = *n.nudger;
    TwinPublisher newcomer;  // a participant with a writer: its endpoint is announced to us
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (nudger.participants_answered() == 0 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(2ms);
    ASSERT_EQ(nudger.participants_answered(), 1u);
    EXPECT_EQ(nudger.participants_seen(), 1u);
    const std::uint64_t made = nudger.announcements();  // 0 unless discovery took over 20 ms
    EXPECT_LT(made, static_cast<std::uint64_t>(g::kNudges));
    std::this_thread::sleep_for(g::kFirstNudge * (1 << (g::kNudges - 1)) + 400ms);
    EXPECT_EQ(nudger.announcements(), made);
  }
}
