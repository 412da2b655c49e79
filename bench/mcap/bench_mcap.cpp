// MCAP recording throughput with TwinState-size messages (208 bytes: what Fast DDS puts on
// the wire for a TwinState with a 12-character target id), against a raw sequential
// write(2) of the same bytes measured first in the same run (counter vs_raw = bytes/s
// over the raw baseline's bytes/s).
//   BM_RawWrite            baseline: the payload bytes, 1 MiB write(2) calls
//   BM_Writer/zstd|none    mcap::Writer into a file (chunking, indexes, CRC, compression)
//   BM_Recorder/zstd|none  the whole recorder: a Cyclone DDS writer in this process ->
//                          Recorder (dds_takecdr, bounded queue) -> mcap::Writer -> file;
//                          counter drops must stay 0 (goal: >= 50k msgs/s)
#include <benchmark/benchmark.h>
#include <dds/dds.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <vector>

#include "despin.h"   // Cyclone types
#include "mcap/despin_schemas.hpp"
#include "mcap/writer.hpp"
#include "recorder.hpp"

namespace mc = despin::mcap;

namespace {
constexpr std::size_t kPayload = 208;
double g_raw_bytes_per_s = 0;

std::string temp_file(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("despin_bench_") + name + "_" + std::to_string(::getpid()))).string();
}

mc::Bytes payload(std::uint64_t k) {
  mc::Bytes b(kPayload, 0);
  b[1] = 1;
  for (std::size_t i = 4; i < kPayload; ++i) b[i] = static_cast<std::uint8_t>((k * 131 + i * 7) >> (i % 5));
  return b;
}

void set_ratio(benchmark::State& st, double bytes) {
  st.SetBytesProcessed(static_cast<std::int64_t>(bytes));
  st.counters["msgs_per_s"] = benchmark::Counter(bytes / kPayload,
                                                 benchmark::Counter::kIsRate);
  if (g_raw_bytes_per_s > 0)
    st.counters["vs_raw"] = benchmark::Counter(bytes / g_raw_bytes_per_s, benchmark::Counter::kIsRate);
}

void BM_RawWrite(benchmark::State& st) {
  const std::size_t n = 200'000;
  std::vector<std::uint8_t> all;
  all.reserve(n * kPayload);
  for (std::size_t k = 0; k < n; ++k) {
    auto p = payload(k);
    all.insert(all.end(), p.begin(), p.end());
  }
  const std::string path = temp_file("raw");
  double bytes = 0, seconds = 0;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    for (std::size_t off = 0; off < all.size(); off += 1u << 20) {
      const std::size_t len = std::min<std::size_t>(1u << 20, all.size() - off);
      if (::write(fd, all.data() + off, len) != static_cast<ssize_t>(len)) st.SkipWithError("write failed");
    }
    ::close(fd);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bytes += static_cast<double>(all.size());
  }
  g_raw_bytes_per_s = bytes / seconds;
  std::filesystem::remove(path);
  set_ratio(st, bytes);
}
BENCHMARK(BM_RawWrite)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.5);

void BM_Writer(benchmark::State& st) {
  const std::size_t n = 200'000;
  std::vector<mc::Bytes> msgs;
  for (std::size_t k = 0; k < 1024; ++k) msgs.push_back(payload(k));
  const std::string path = temp_file("writer");
  mc::WriterOptions o;
  o.compression = st.range(0) ? mc::Compression::Zstd : mc::Compression::None;
  double bytes = 0;
  for (auto _ : st) {
    mc::Writer w(path, o);
    const auto c = w.add_channel(mc::despin_channel("TwinState", w.add_schema(mc::despin_schema("TwinState"))));
    for (std::size_t k = 0; k < n; ++k)
      w.write(mc::MessageRef{c, static_cast<std::uint32_t>(k), k * 20'000'000ull, k * 20'000'000ull, msgs[k % 1024]});
    w.close();
    bytes += static_cast<double>(n * kPayload);
  }
  std::filesystem::remove(path);
  set_ratio(st, bytes);
}
BENCHMARK(BM_Writer)->Arg(0)->Arg(1)->ArgName("zstd")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Recorder(benchmark::State& st) {
  ::setenv("DESPIN_DOMAIN_ID", "199", 0);
  ::setenv("CYCLONEDDS_URI", "file://" DESPIN_SOURCE_DIR "/deploy/dds/cyclonedds-loopback.xml", 0);
  const std::size_t n = 100'000;
  const std::string path = temp_file("recorder");
  mc::WriterOptions o;
  o.compression = st.range(0) ? mc::Compression::Zstd : mc::Compression::None;
  double bytes = 0, drops = 0;
  for (auto _ : st) {
    st.PauseTiming();
    mc::Writer w(path, o);
    despin::ground::RecorderOptions ro;
    ro.topics = "despin_TwinState";
    despin::ground::Recorder rec(w, ro);
    const dds_entity_t pp = dds_create_participant(199, nullptr, nullptr);
    const dds_entity_t tp = dds_create_topic(pp, &despin_TwinState_desc, "despin_TwinState", nullptr, nullptr);
    dds_qos_t* q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);  // as the onboard writers (deploy/dds)
    const dds_entity_t wr = dds_create_writer(pp, tp, q, nullptr);
    dds_delete_qos(q);
    rec.wait_for_writers("despin_TwinState", 1, std::chrono::seconds(10));
    despin_TwinState s{};
    s.target_id = const_cast<char*>("DMSP-5D2-F13");
    st.ResumeTiming();
    for (std::size_t k = 0; k < n; ++k) {
      s.seq = k;
      s.t_s = 0.02 * static_cast<double>(k);
      dds_write(wr, &s);
    }
    dds_wait_for_acks(wr, DDS_SECS(30));
    for (int i = 0; i < 3000; ++i) {
      const auto c = rec.counters().at("despin_TwinState");
      if (c.written + c.dropped >= n) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    rec.stop();
    w.close();
    st.PauseTiming();
    const auto c = rec.counters().at("despin_TwinState");
    drops += static_cast<double>(c.dropped + (n - c.received));
    bytes += static_cast<double>(c.written) * kPayload;
    dds_delete(pp);
    st.ResumeTiming();
  }
  std::filesystem::remove(path);
  set_ratio(st, bytes);
  st.counters["drops"] = drops;
}
BENCHMARK(BM_Recorder)->Arg(0)->Arg(1)->ArgName("zstd")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
