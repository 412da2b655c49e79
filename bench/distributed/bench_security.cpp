// BM_SecureOverPlain: the same light DMSP lockstep run (400 pulses, recorded) distributed
// plain (arg 0), with DDS Security and despin's governance (arg 1: PKI-DH, access control,
// RTPS messages encrypted, the command path's submessages signed; docs/security.md), and with
// the earlier governance that also encrypted every submessage and every payload (arg 2: three
// AES-GCM operations per sample instead of one), in the same process one after the other. The
// figures of merit are secure / plain pulses/s (goal >= 0.9) and the recorder's messages/s,
// printed at the end. The PKI is made once with deploy/security/make-pki.sh into a temporary
// folder; arg 2's is a copy with the governance rewritten and re-signed by the same CA.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "distributed_run.hpp"
#include "scenario/scenario_loader.hpp"

namespace {

using namespace despin;
double g_pps[3] = {0.0, 0.0, 0.0}, g_msgs_per_s[3] = {0.0, 0.0, 0.0};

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

void BM_SecureOverPlain(benchmark::State& st) {
  const int secure = static_cast<int>(st.range(0));
  const auto scn = scenario::load_scenario(DESPIN_SOURCE_DIR "/deploy/scenarios/dmsp-5d2-f11.pbtxt",
                                           {{"jitter.angle_1.sigma_urad", "40"},
                                            {"jitter.angle_2.sigma_urad", "40"},
                                            {"run.pulses", "400"},
                                            {"optimiser.map_resolution", "32"},
                                            {"laser.rays_per_pulse", "2000"},
                                            {"optimiser.candidates", "2"}});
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
  for (auto _ : st) {
    opt.record_path = scratch() + "/run-" + std::to_string(secure) + "-" + std::to_string(i++) + ".mcap";
    auto r = services::run_distributed(scn, stop, opt);
    g_pps[secure] = r.report["pulses_per_s"].get<double>();
    double written = 0.0;
    for (const auto& [topic, c] : r.report["recording"]["counters"]["topics"].items()) written += c["written"].get<double>();
    g_msgs_per_s[secure] = written / r.report["wall_time_s"].get<double>();
  }
  st.counters["pulses_per_s"] = g_pps[secure];
  st.counters["recorder_msgs_per_s"] = g_msgs_per_s[secure];
}

}  // namespace

BENCHMARK(BM_SecureOverPlain)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

// Called by main() after the benchmarks: the ratios, when both ran.
void print_security_ratios() {
  if (g_pps[0] > 0 && g_pps[1] > 0) {
    std::cout << "secure / plain lockstep pulses/s = " << g_pps[1] << " / " << g_pps[0] << " = " << g_pps[1] / g_pps[0]
              << " (goal >= 0.9); recorder msgs/s = " << g_msgs_per_s[1] << " / " << g_msgs_per_s[0] << " = "
              << g_msgs_per_s[1] / g_msgs_per_s[0] << std::endl;
  }
  if (g_pps[0] > 0 && g_pps[2] > 0) {
    std::cout << "earlier governance (ENCRYPT at rtps, submessage and payload level) / plain pulses/s = " << g_pps[2]
              << " / " << g_pps[0] << " = " << g_pps[2] / g_pps[0] << "; recorder msgs/s = " << g_msgs_per_s[2] / g_msgs_per_s[0]
              << std::endl;
  }
  std::error_code ec;
  std::filesystem::remove_all(scratch(), ec);
}
