// despin report's logic: pulse rows rebuilt from a recording of Fast DDS CDR samples,
// joined by seq with make_record's field mapping, and the mission outputs written.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "despin.h"
#include "despinPubSubTypes.h"
#include "mcap/despin_schemas.hpp"
#include "mcap/writer.hpp"
#include "mission/outputs/mission_outputs.hpp"
#include "recorded_mission.hpp"

namespace mc = despin::mcap;

namespace {

class Recording {
 public:
  Recording() {
    auto s = std::make_unique<mc::MemorySink>();
    mem_ = s.get();
    w_ = std::make_unique<mc::Writer>(std::move(s));
  }
  template <class T, class PubSub>
  void add(const T& sample, std::string_view type) {
    PubSub ts;
    T copy = sample;
    eprosima::fastrtps::rtps::SerializedPayload_t p(ts.getSerializedSizeProvider(&copy)());
    ASSERT_TRUE(ts.serialize(&copy, &p));
    auto it = ch_.find(std::string(type));
    if (it == ch_.end())
      it = ch_.emplace(std::string(type), w_->add_channel(mc::despin_channel(type, w_->add_schema(mc::despin_schema(type))))).first;
    w_->write(mc::MessageRef{it->second, 0, t_, t_, std::span<const std::uint8_t>(p.data, p.length)});
    ++t_;
  }
  mc::Reader finish() {
    w_->close();
    return mc::Reader(mem_->bytes());
  }

 private:
  mc::MemorySink* mem_;
  std::unique_ptr<mc::Writer> w_;
  std::map<std::string, std::uint16_t> ch_;
  std::uint64_t t_ = 1;
};

despin::TwinState state(std::uint64_t k, const std::string& target, bool end = false,
                        std::uint64_t applied = UINT64_MAX) {
  despin::TwinState s;
  s.pulses_applied(applied == UINT64_MAX ? k : applied);
  s.seq(k);
  s.t_s(0.02 * k);
  s.target_id(target);
  s.omega_BN_B_rad_s({0.1, 0.2 - 0.01 * k, 0.3});
  s.L_N_kgm2_s({1.0 * k, 2.0, 3.0});
  s.end_of_run(end);
  return s;
}

}  // namespace

TEST(MissionReport, PulseRowsFollowMakeRecordAndOutputsAreWritten) {
  Recording rec;
  const std::string T = "DMSP";
  // Pulses 0..3: 0 and 2 fired, 1 held by the optimiser, 3 never got its result in time
  // (the twin did not apply it: a deadline miss), then the end-of-run state 4. An
  // interleaved second target is ignored.
  for (std::uint64_t k = 0; k < 4; ++k) {
    rec.add<despin::TwinState, despin::TwinStatePubSubType>(state(k, T), "TwinState");
    rec.add<despin::TwinState, despin::TwinStatePubSubType>(state(k, "OTHER"), "TwinState");
    despin::AimCommand a;
    a.seq(k);
    a.target_id(T);
    a.hold_fire(k == 1);
    a.aim_dir_N({0, 0, 1});
    a.aim_point_B_m({0.5, 0.0, 0.1 * k});
    rec.add<despin::AimCommand, despin::AimCommandPubSubType>(a, "AimCommand");
    if (k == 3) continue;
    despin::PulseResult p;
    p.seq(k);
    p.target_id(T);
    p.held(k == 1);
    if (k != 1) {
      p.delta_L_N_kgm2_s({-1e-3, 0, 2e-3 * (k + 1)});
      p.delta_L_B_kgm2_s({1e-3, 0, 0});
      p.energy_fired_J(100);
      p.energy_on_target_J(70);
      p.energy_missed_J(30);
      p.hits(1000 + static_cast<int>(k));
      p.mean_cm_Ns_J(5e-5);
    }
    rec.add<despin::PulseResult, despin::PulseResultPubSubType>(p, "PulseResult");
  }
  rec.add<despin::TwinState, despin::TwinStatePubSubType>(state(4, T, true, 3), "TwinState");
  const mc::Reader r = rec.finish();

  const auto m = despin::ground::mission_from_recording(r);
  EXPECT_EQ(m.target_id, T);
  EXPECT_EQ(m.twin_states, 5u);
  ASSERT_EQ(m.records.size(), 4u);   // the pulse join: pulse 3 is a held deadline miss
  EXPECT_EQ(m.deadline_misses, 1u);
  EXPECT_FALSE(m.truncated);
  EXPECT_TRUE(m.records[3].held);
  EXPECT_EQ(m.records[3].energy_fired_J, 0.0);
  EXPECT_EQ(m.records[0].seq, 0u);
  EXPECT_FALSE(m.records[0].held);
  EXPECT_EQ(m.records[0].hits, 1000);
  EXPECT_DOUBLE_EQ(m.records[0].delta_L_N_kgm2_s.z(), 2e-3);
  EXPECT_TRUE(m.records[1].held);
  EXPECT_EQ(m.records[1].energy_fired_J, 0.0);
  EXPECT_DOUBLE_EQ(m.records[2].aim_point_B_m.z(), 0.2);
  EXPECT_DOUBLE_EQ(m.records[2].omega_BN_B_rad_s.y(), 0.18);
  EXPECT_DOUBLE_EQ(m.initial_L_N_kgm2_s.x(), 0.0);
  EXPECT_DOUBLE_EQ(m.final_L_N_kgm2_s.x(), 4.0);   // the end-of-run state

  const auto dir = std::filesystem::temp_directory_path() / ("despin_report_" + std::to_string(::getpid()));
  despin::mission::SummaryInputs in;
  in.rep_rate_hz = 50;
  despin::ground::write_recorded_report(m, in, dir.string());
  const auto rows = despin::mission::read_pulses_csv((dir / "pulses.csv").string());
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[2].hits, 1002);
  const auto j = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  EXPECT_EQ(j.at("pulses_fired").get<int>(), 2);
  EXPECT_DOUBLE_EQ(j.at("energy_fired_J").get<double>(), 200.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "omega.png"));
  std::filesystem::remove_all(dir);
}

TEST(MissionReport, AnAppliedPulseWithoutItsRecordedResultIsAnErrorNamingIt) {
  Recording rec;
  const std::string T = "DMSP";
  for (std::uint64_t k = 0; k < 3; ++k) {
    rec.add<despin::TwinState, despin::TwinStatePubSubType>(state(k, T), "TwinState");
    despin::AimCommand a;
    a.seq(k);
    a.target_id(T);
    rec.add<despin::AimCommand, despin::AimCommandPubSubType>(a, "AimCommand");
    if (k == 1) continue;  // the twin applied it (state 2 says so), the recording lacks it
    despin::PulseResult p;
    p.seq(k);
    p.target_id(T);
    rec.add<despin::PulseResult, despin::PulseResultPubSubType>(p, "PulseResult");
  }
  rec.add<despin::TwinState, despin::TwinStatePubSubType>(state(3, T, true), "TwinState");
  const mc::Reader r = rec.finish();
  try {
    despin::ground::mission_from_recording(r);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "pulse-cycle samples lost: PulseResult 1 missing");
  }
}

TEST(MissionReport, RecordingWithoutTwinStateIsRefused) {
  Recording rec;
  despin::AimCommand a;
  rec.add<despin::AimCommand, despin::AimCommandPubSubType>(a, "AimCommand");
  const mc::Reader r = rec.finish();
  EXPECT_THROW(despin::ground::mission_from_recording(r), std::runtime_error);
}
