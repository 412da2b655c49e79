// Writes the MCAP and DDS seed inputs of fuzz/corpus/ (run from fuzz/: build-fuzz/fuzz/fuzz_make_seeds).
// The MCAP seeds carry two tiny schemas (not the whole despin.idl) to keep them small.
#include <cstdio>
#include <fstream>
#include <memory>
#include "despinPubSubTypes.h"
#include "mcap/writer.hpp"
#include "mcap/sink.hpp"
using namespace despin::mcap;
static void put(const std::string& p, const std::vector<uint8_t>& b) { std::ofstream(p, std::ios::binary).write((const char*)b.data(), b.size()); }
template <class PS> void dds(int which, const char* name, typename PS::type s) {
  PS t; eprosima::fastrtps::rtps::SerializedPayload_t pl(t.getSerializedSizeProvider(&s)());
  t.serialize(&s, &pl);
  std::vector<uint8_t> b{(uint8_t)which}; b.insert(b.end(), pl.data, pl.data + pl.length);
  put(std::string("corpus/dds_samples/") + name, b);
}
int main() {
  for (int z = 0; z < 2; ++z) {
    auto sink = std::make_unique<MemorySink>(); auto* mem = sink.get();
    WriterOptions o; o.chunk_size_bytes = 400; o.compression = z ? Compression::Zstd : Compression::None;
    Writer w(std::move(sink), o);
    auto s1 = w.add_schema(Schema{0, "despin::TwinState", "omgidl", "module despin { struct TwinState { unsigned long long seq; }; };"});
    auto c1 = w.add_channel(Channel{0, s1, "despin_TwinState", "cdr", {{"qos", "reliable"}}});
    auto s2 = w.add_schema(Schema{0, "despin::PulseResult", "omgidl", "module despin { struct PulseResult { double t_s; }; };"});
    auto c2 = w.add_channel(Channel{0, s2, "despin_PulseResult", "cdr", {}});
    for (uint32_t i = 0; i < 12; ++i) { Bytes p = {0,1,0,0}; for (int k = 0; k < 24; ++k) p.push_back(uint8_t(i*7+k));
      w.write(MessageRef{(i%2)?c2:c1, i/2, 1000000000ull + i*20000000ull, 1000000000ull + i*20000000ull, p}); }
    w.close();
    const Bytes& b = mem->bytes();
    put(z ? "corpus/mcap_reader/zstd.mcap" : "corpus/mcap_reader/plain.mcap", b);
    put(z ? "corpus/mcap_recover/zstd_cut.mcap" : "corpus/mcap_recover/plain_cut.mcap", Bytes(b.begin(), b.begin() + b.size() * 2 / 3));
    put(z ? "corpus/mcap_recover/zstd.mcap" : "corpus/mcap_recover/plain.mcap", b);
  }
  despin::TwinState ts; ts.seq(3); ts.target_id("dmsp");
  dds<despin::TwinStatePubSubType>(0, "twin_state", ts);
  dds<despin::PointingDisturbancePubSubType>(1, "pointing_disturbance", {});
  dds<despin::AimCommandPubSubType>(2, "aim_command", {});
  dds<despin::PulseResultPubSubType>(3, "pulse_result", {});
  despin::MeritMap mm; mm.target_id("dmsp"); mm.n(2); mm.merit({1.f, 2.f, 3.f, 4.f}); mm.valid({1, 0, 1, 1});
  dds<despin::MeritMapPubSubType>(4, "merit_map", mm);
  dds<despin::RotationMeasurementPubSubType>(5, "rotation_measurement", {});
  dds<despin::ServiceStatusPubSubType>(6, "service_status", {});
  despin::ScenarioAnnouncement sa; sa.target_id("dmsp"); sa.scenario_text("run { pulses: 3 }");
  dds<despin::ScenarioAnnouncementPubSubType>(7, "scenario_announcement", sa);
  dds<despin::RunControlPubSubType>(8, "run_control", {});
  despin::PlantTruth pt; pt.target_id("dmsp"); pt.seq(3);
  dds<despin::PlantTruthPubSubType>(9, "plant_truth", pt);
  despin::OperatorAction oa; oa.target_id("dmsp"); oa.operator_name("alice"); oa.kind(despin::ACTION_ACKNOWLEDGE_ALARM);
  oa.alarm_id("service_silent/despin-tracer"); oa.accepted(true);
  dds<despin::OperatorActionPubSubType>(10, "operator_action", oa);
  despin::MissionForecast mf; mf.target_id("dmsp"); mf.seq(7);
  dds<despin::MissionForecastPubSubType>(11, "mission_forecast", mf);
  despin::Alarm al; al.alarm_id("service_silent/despin-tracer"); al.rule("service_silent"); al.subject("despin-tracer");
  al.level(despin::ALARM_CRITICAL); al.state(despin::ALARM_ACKNOWLEDGED); al.value(0.55); al.limit(0.5); al.unit("s");
  al.acknowledged_by("alice"); al.detail("despin-tracer silent for 0.55 s > 2 heartbeats (0.5 s)");
  dds<despin::AlarmPubSubType>(12, "alarm", al);
}
