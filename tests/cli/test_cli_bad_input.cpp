// Issue 14 at the front door: `despin check` refuses exactly what `despin run` would, every
// refusal is one message and exit 1, and nothing hangs.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "mcap/despin_schemas.hpp"
#include "mcap/writer.hpp"
#include "run_despin.hpp"

namespace {

using despin_cli_test::despin;
using despin_cli_test::Result;

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";
const std::string kMeshes = std::string(DESPIN_SOURCE_DIR) + "/tests/data/meshes/";

bool contains(const Result& r, const std::string& s) { return r.out.find(s) != std::string::npos; }

// check and run agree on a refusal: both exit 1 with `message`.
void expect_both_refuse(const std::string& args, const std::string& message) {
  const Result c = despin("check " + kDmsp + " " + args);
  EXPECT_EQ(c.status, 1) << c.out;
  EXPECT_EQ(c.out.rfind("despin check: ", 0), 0u) << c.out;
  EXPECT_TRUE(contains(c, message)) << c.out;
  const Result r = despin("run " + kDmsp + " " + args + " --no-plots --out /nonexistent-despin-out");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_TRUE(contains(r, message)) << r.out;
}

TEST(BadInputCli, CheckLoadsTheMeshAsRunDoes) {
  expect_both_refuse("--set target.mesh_path=" + kMeshes + "tetra_inward.obj",
                     "mesh '" + kMeshes + "tetra_inward.obj': wound inward: signed volume");
  expect_both_refuse("--set target.mesh_path=" + kMeshes + "tetra_index_out_of_range.gltf",
                     "cannot use: assimp reports \"Some faces had out-of-range indices. Those "
                     "faces were dropped.\"");
}

TEST(BadInputCli, LaserInsideTheTargetRefusedByCheck) {
  // The merit maps refused this only mid-run ("laser ... inside the target's bounding sphere").
  expect_both_refuse("--set geometry.laser_position_N_m.x=-0.5",
                     "geometry.laser_position_N_m: distance 0.5 m is inside the target's "
                     "bounding sphere (radius");
}

// The distributed supervisor refuses the same scenario before it starts any service (the
// optimiser used to fail inside its first merit map), with check's message word for word.
TEST(BadInputCli, LaserInsideTheTargetRefusedBeforeServicesStart) {
  const std::string set = " --set geometry.laser_position_N_m.x=-0.5";
  const Result c = despin("check " + kDmsp + set);
  ASSERT_EQ(c.status, 1) << c.out;
  const std::string message = c.out.substr(std::string("despin check: ").size());
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("despin_laser_inside_" + std::to_string(::getpid()));
  const Result r = despin("run " + kDmsp + set + " --mode distributed --insecure --no-plots --no-record --out " +
                          out.string());
  EXPECT_EQ(r.status, 1) << r.out;
  const size_t last = r.out.rfind("despin run: ");
  ASSERT_NE(last, std::string::npos) << r.out;
  EXPECT_EQ(r.out.substr(last), "despin run: " + message);
  EXPECT_EQ(r.out.find("services ready"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("despin-optimiser"), std::string::npos) << r.out;
  std::filesystem::remove_all(out);
}

TEST(BadInputCli, MeritExpressionRefusedByCheck) {
  expect_both_refuse("--set 'optimiser.merit_expression=sqrt(-1)'",
                     "optimiser.merit_expression: evaluates to nan at Lx=-0.01");
  expect_both_refuse("--set 'optimiser.merit_expression=Lz = 1'",
                     "optimiser.merit_expression: assignment is not allowed");
}

TEST(BadInputCli, StopFlagsAreBoundedNeverWrapped) {
  const Result neg = despin("run " + kDmsp + " --pulses -1 --no-plots");
  EXPECT_EQ(neg.status, 1) << neg.out;
  EXPECT_TRUE(contains(neg, "override 'run.pulses=-1': bad value '-1' for field 'run.pulses' of "
                            "type uint64")) << neg.out;
  const Result seed = despin("run " + kDmsp + " --seed 18446744073709551616 --pulses 1 --no-plots");
  EXPECT_EQ(seed.status, 1) << seed.out;
  EXPECT_TRUE(contains(seed, "bad value '18446744073709551616' for field 'run.seed' of type uint64"))
      << seed.out;
  const Result dur = despin("run " + kDmsp + " --duration 1e300 --no-plots");
  EXPECT_EQ(dur.status, 1) << dur.out;
  EXPECT_TRUE(contains(dur, "run.duration_s = 1e+300 s: allowed range [0.02, 315576000] s"))
      << dur.out;
  const Result rev = despin("run " + kDmsp + " --revolutions 1e300 --no-plots");
  EXPECT_EQ(rev.status, 1) << rev.out;
  EXPECT_TRUE(contains(rev, "run.revolutions = 1e+300: allowed range")) << rev.out;
}

// A whole-de-spin flag on a run that is not one is refused, not silently ignored.
TEST(BadInputCli, ModelFlagsOutsideAnUntilCaptureRunRefused) {
  for (const char* flag : {"--tie-rings", "--max-cells 5", "--exact-windows 2"}) {
    const Result r = despin("run " + kDmsp + " --pulses 1 --no-plots " + flag);
    EXPECT_EQ(r.status, 1) << flag << ": " << r.out;
    const std::string name = std::string(flag).substr(0, std::string(flag).find(' '));
    EXPECT_TRUE(contains(r, name + ": only for an in-process, open-loop --until-capture run")) << r.out;
  }
}

TEST(BadInputCli, FifoScenarioRefusedAtOnce) {
  const std::string fifo = std::filesystem::temp_directory_path() /
                           ("despin_cli_fifo_" + std::to_string(::getpid()) + ".pbtxt");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Result r = despin("check " + fifo);
  std::filesystem::remove(fifo);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_TRUE(contains(r, "despin check: " + fifo +
                              ": cannot read: not a regular file (a device, FIFO or socket)"))
      << r.out;
}

TEST(BadInputCli, ReportRefusesADataCrcMismatchUnlessIgnored) {
  namespace mcap = despin::mcap;
  const std::string path = std::filesystem::temp_directory_path() /
                           ("despin_cli_crc_" + std::to_string(::getpid()) + ".mcap");
  {
    mcap::Writer w(path);
    const auto s = w.add_schema(mcap::despin_schema("TwinState"));
    const auto c = w.add_channel(mcap::despin_channel("TwinState", s));
    const mcap::Bytes payload = {0x00, 0x01, 0x00, 0x00, 1, 2, 3, 4};
    w.write(mcap::MessageRef{c, 0, 1000, 1000, payload});
    w.close();
  }
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const size_t at = bytes.find("module despin");
  ASSERT_NE(at, std::string::npos);
  bytes[at + 2] ^= 0x20;  // one flipped bit in the schema text: no chunk CRC covers it
  std::ofstream(path, std::ios::binary) << bytes;

  const std::string out = std::filesystem::temp_directory_path() / "despin_cli_crc_out";
  const Result r = despin("report " + path + " --out " + out);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_TRUE(contains(r, "despin report: " + path + ": DataEnd data_section_crc mismatch at offset "))
      << r.out;
  EXPECT_TRUE(contains(r, "the data section is corrupt; --ignore-crc reads it anyway (forensics)")) << r.out;
  // --ignore-crc gets past the CRC (this recording has no pulses to report, a different error).
  const Result f = despin("report " + path + " --ignore-crc --out " + out);
  EXPECT_FALSE(contains(f, "data_section_crc")) << f.out;
  std::filesystem::remove(path);
  std::filesystem::remove_all(out);
}

TEST(BadInputCli, OutputPathTakenByADirectoryRefusedBeforeTheRunNoPartialLeft) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() /
                                    ("despin_cli_out_" + std::to_string(::getpid()));
  std::filesystem::create_directories(out / "summary.json");
  const Result r = despin("run " + kDmsp + " --pulses 3 --no-plots --out " + out.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_TRUE(contains(r, "despin run: " + (out / "summary.json").string() +
                              ": a directory is in the way of the output file; remove it or "
                              "choose another --out"))
      << r.out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
  std::filesystem::remove_all(out);
}

}  // namespace

// Secure by default (docs/security.md): a distributed run without --security-dir uses the
// default PKI; when it is missing, one message names it and the ways out, exit 1, before
// any service starts or any output is made.
TEST(BadInputCli, DistributedRunWithoutItsPkiRefusedAtOnce) {
  const std::filesystem::path base =
      std::filesystem::temp_directory_path() / ("despin_no_pki_" + std::to_string(::getpid()));
  const std::string pki = (base / "pki").string(), out = (base / "out").string();
  ::setenv("DESPIN_PKI_DIR", pki.c_str(), 1);
  const Result r = despin_cli_test::despin("run " + kDmsp + " --mode distributed --no-plots --out " + out);
  ::unsetenv("DESPIN_PKI_DIR");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(r.out, "despin run: DDS Security is on by default and its PKI " + pki +
                       " is missing or incomplete: make it with `deploy/security/make-pki.sh --out " + pki +
                       "` (deploy/quickstart.sh and the install do), or pass --security-dir DIR; --insecure runs "
                       "without security (development only; docs/security.md)\n");
  EXPECT_FALSE(std::filesystem::exists(out));
  const Result both = despin_cli_test::despin("run " + kDmsp + " --mode distributed --insecure --security-dir " + pki);
  EXPECT_EQ(both.status, 2) << both.out;
  EXPECT_TRUE(contains(both, "--security-dir excludes --insecure")) << both.out;
}
