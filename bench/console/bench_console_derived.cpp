// What the derived Foxglove channels (common/foxglove/derived_channels.hpp) cost per pulse on
// the console's taking thread, against what the console does with every sample anyway,
// measured first in the same run (counter vs_copy = the derived pulse's time over the copy's):
//   BM_CopyPulse     baseline: one pulse's three samples (TwinState, AimCommand, PulseResult;
//                    Fast DDS CDR) copied into shared buffers, as Console::forward does
//   BM_DerivedPulse  the same three samples through DerivedChannels: a FrameTransform and a
//                    pulse SceneUpdate (aim, beam, 32 recent hits) as JSON, plus the copies
// Counter us_per_pulse: microseconds per pulse.
#include <benchmark/benchmark.h>

#include <memory>

#include "../../tests/unit/foxglove/cdr_samples.hpp"
#include "foxglove/derived_channels.hpp"

namespace fx = despin::foxglove;

namespace {

struct Pulse {
  std::vector<std::uint8_t> state, aim, result;
};

Pulse pulse(std::uint64_t k) {
  despin::TwinState s;
  s.seq(k);
  s.t_s(0.02 * k);
  s.target_id("DMSP-5D2-F11");
  s.q_BN_wxyz({0.9, 0.1, 0.3, 0.2});
  despin::AimCommand a;
  a.seq(k);
  a.aim_dir_N({1, 0, 0});
  a.aim_point_B_m({-0.5, 0.1, 0.2});
  despin::PulseResult r;
  r.seq(k);
  r.hits(1500);
  return {cdr_of<despin::TwinState, despin::TwinStatePubSubType>(s), cdr_of<despin::AimCommand, despin::AimCommandPubSubType>(a),
          cdr_of<despin::PulseResult, despin::PulseResultPubSubType>(r)};
}

fx::SceneMesh mesh() {
  fx::SceneMesh m;
  m.vertices_B_m = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  m.face_material = {0};
  m.material_names = {"aluminium"};
  m.laser_position_N_m = {-80, 0, 0};
  return m;
}

std::vector<std::uint8_t> scenario() {
  despin::ScenarioAnnouncement a;
  a.scenario_hash(1);
  return cdr_of<despin::ScenarioAnnouncement, despin::ScenarioAnnouncementPubSubType>(a);
}

void copy(const Pulse& p) {
  for (const auto* b : {&p.state, &p.aim, &p.result}) benchmark::DoNotOptimize(std::make_shared<const std::vector<std::uint8_t>>(*b));
}

void BM_CopyPulse(benchmark::State& st) {
  const Pulse p = pulse(1);
  for (auto _ : st) copy(p);
  st.counters["us_per_pulse"] = benchmark::Counter(static_cast<double>(st.iterations()) * 1e-6,
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_DerivedPulse(benchmark::State& st) {
  fx::DerivedChannels d([](const std::string&) { return mesh(); });
  d.on_sample("despin_ScenarioAnnouncement", scenario(), 0);
  std::vector<Pulse> pulses;
  for (std::uint64_t k = 0; k < 64; ++k) pulses.push_back(pulse(k));
  std::size_t i = 0, bytes = 0;
  for (auto _ : st) {
    const Pulse& p = pulses[i++ % pulses.size()];
    copy(p);
    for (const auto& m : d.on_sample("despin_TwinState", p.state, 1)) benchmark::DoNotOptimize(m.json.data());
    benchmark::DoNotOptimize(d.on_sample("despin_AimCommand", p.aim, 1));
    for (const auto& m : d.on_sample("despin_PulseResult", p.result, 1)) bytes += m.json.size();
  }
  st.counters["us_per_pulse"] = benchmark::Counter(static_cast<double>(st.iterations()) * 1e-6,
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.counters["json_bytes_per_pulse_scene"] = static_cast<double>(bytes) / static_cast<double>(st.iterations());
}

}  // namespace

BENCHMARK(BM_CopyPulse);
BENCHMARK(BM_DerivedPulse);
BENCHMARK_MAIN();
