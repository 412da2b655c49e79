// BM_SecureOverPlain: the same light DMSP lockstep run (400 pulses, recorded) distributed
// plain (arg 0), with DDS Security and despin's governance (arg 1: PKI-DH, access control,
// RTPS messages encrypted, the command path's submessages signed; docs/security.md), and with
// the earlier governance that also encrypted every submessage and every payload (arg 2: three
// AES-GCM operations per sample instead of one), in the same process one after the other.
// BM_SecureOverPlainReference: plain (0) and despin's governance (1) at the project's reference
// DMSP settings (the main job's: no overrides but run.pulses), what a user's run costs.
// The figures of merit, printed at the end as medians over every run of each case, are secure /
// plain pulses/s (goal >= 0.9) and the recorder's messages/s. One command for both:
//   bench_distributed --benchmark_filter='SecureOverPlain(Reference)?/[01]/' --benchmark_repetitions=3
// The PKI is made once with deploy/security/make-pki.sh into a temporary folder; arg 2's is a
// copy with the governance rewritten and re-signed by the same CA.
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "distributed_run.hpp"
#include "scenario/scenario_loader.hpp"

namespace {

using namespace despin;
// Every run's figures, by case ("light", "reference") and arg.
std::map<std::pair<std::string, int>, std::vector<double>> g_pps, g_msgs_per_s;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string scratch() {
  static const std::string dir = [] {
    std::string d = (std::filesystem::temp_directory_path() / ("despin-bench-sec-" + std::to_string(::getpid())))
                        .string();
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// make-pki.sh for this process's domain; "" when it failed.
std::string pki() {
  static const std::string dir = [] {
    const std::string out = scratch() + "/pki";
    const char* domain = std::getenv("DESPIN_DOMAIN_ID");
    const std::string d = domain ? domain : "190";
    const std::string cmd = std::string(DESPIN_SOURCE_DIR) + "/deploy/security/make-pki.sh --out " + out +
                            " --domains " + d + "-" + d + " --despin " + DESPIN_BIN_DIR + "/despin >/dev/null";
    return std::system(cmd.c_str()) == 0 ? out : std::string();
  }();
  return dir;
}

// A copy of pki() whose governance ENCRYPTs at all three levels (every rule's metadata and
// data too); "" when that failed.
std::string pki_triple() {
  static const std::string dir = [] {
    const std::string base = pki(), out = scratch() + "/pki-triple";
    if (base.empty()) return std::string();
    const std::string cmd = "cp -a " + base + " " + out + " && sed -i -E 's#<(metadata|data)_protection_kind>[A-Z_]+<#<\\1_protection_kind>ENCRYPT<#' " +
                            out + "/governance.xml && openssl smime -sign -in " + out + "/governance.xml -text -out " + out +
                            "/governance.p7s -signer " + out + "/ca.pem -inkey " + out + "/ca.key";
    return std::system(cmd.c_str()) == 0 ? out : std::string();
  }();
  return dir;
}

void secure_over_plain(benchmark::State& st, const std::string& which,
                       const std::vector<scenario::Override>& overrides) {
  const int secure = static_cast<int>(st.range(0));
  const auto scn = scenario::load_scenario(DESPIN_SOURCE_DIR "/deploy/scenarios/dmsp-5d2-f11.pbtxt", overrides);
  const auto stop = mission::stop_rule(scn);
  services::DistributedOptions opt;
  opt.service_dir = DESPIN_BIN_DIR;
  if (secure) {
    opt.security_dir = secure == 2 ? pki_triple() : pki();
    if (opt.security_dir.empty()) {
      st.SkipWithError("make-pki.sh failed");
      return;
    }
  }
  int i = 0;
  double pps = 0.0, msgs = 0.0;
  for (auto _ : st) {
    opt.record_path = scratch() + "/run-" + which + "-" + std::to_string(secure) + "-" + std::to_string(i++) + ".mcap";
    auto r = services::run_distributed(scn, stop, opt);
    pps = r.report["pulses_per_s"].get<double>();
    double written = 0.0;
    for (const auto& [topic, c] : r.report["recording"]["counters"]["topics"].items()) written += c["written"].get<double>();
    msgs = written / r.report["wall_time_s"].get<double>();
    g_pps[{which, secure}].push_back(pps);
    g_msgs_per_s[{which, secure}].push_back(msgs);
  }
  st.counters["pulses_per_s"] = pps;
  st.counters["recorder_msgs_per_s"] = msgs;
}

void BM_SecureOverPlain(benchmark::State& st) {
  secure_over_plain(st, "light",
                    {{"jitter.angle_1.sigma_urad", "40"},
                     {"jitter.angle_2.sigma_urad", "40"},
                     {"run.pulses", "400"},
                     {"optimiser.map_resolution", "32"},
                     {"laser.rays_per_pulse", "2000"},
                     {"optimiser.candidates", "2"}});
}

// The reference DMSP run as `despin run deploy/scenarios/dmsp-5d2-f11.pbtxt` makes it, shorter.
void BM_SecureOverPlainReference(benchmark::State& st) { secure_over_plain(st, "reference", {{"run.pulses", "200"}}); }

}  // namespace

BENCHMARK(BM_SecureOverPlain)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_SecureOverPlainReference)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

// Called by main() after the benchmarks: the ratios, when both ran.
void print_security_ratios() {
  const auto ratio = [](const std::string& which, int secure, const std::string& name) {
    const double p0 = median(g_pps[{which, 0}]), p1 = median(g_pps[{which, secure}]);
    const double m0 = median(g_msgs_per_s[{which, 0}]), m1 = median(g_msgs_per_s[{which, secure}]);
    if (p0 <= 0 || p1 <= 0) return;
    std::cout << which << " settings, " << name << " / plain lockstep pulses/s (median of " << g_pps[{which, secure}].size()
              << " and " << g_pps[{which, 0}].size() << " runs) = " << p1 << " / " << p0 << " = " << p1 / p0
              << (secure == 1 ? " (goal >= 0.9)" : "") << "; recorder msgs/s = " << m1 << " / " << m0 << " = " << m1 / m0
              << std::endl;
  };
  ratio("light", 1, "secure");
  ratio("reference", 1, "secure");
  ratio("light", 2, "earlier governance (ENCRYPT at rtps, submessage and payload level)");
  std::error_code ec;
  std::filesystem::remove_all(scratch(), ec);
}
