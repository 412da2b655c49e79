// HostPlacement: the rig file and --place read and checked, and the commands that start each
// process on its host (ip netns exec, the host's profiles). No namespace is created here.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "host_placement.hpp"

using namespace despin::services;

namespace {

struct Rig {
  std::string dir = ::testing::TempDir() + "/rig-" + std::to_string(::getpid());
  std::string file = dir + "/hosts.rig";
  explicit Rig(const std::string& extra = "") {
    std::filesystem::create_directories(dir);
    for (const char* f : {"/fo.xml", "/co.xml", "/fg.xml", "/cg.xml"}) std::ofstream(dir + f) << "x";
    std::ofstream(file) << "# test rig\n"
                        << "host onboard netns=ns-a address=10.231.0.1 fastdds=" << dir << "/fo.xml cyclonedds=" << dir
                        << "/co.xml\n"
                        << "host ground netns=ns-b address=10.231.0.2 fastdds=" << dir << "/fg.xml cyclonedds=" << dir
                        << "/cg.xml\n"
                        << extra;
  }
  ~Rig() { std::filesystem::remove_all(dir); }
};

std::string error_of(const std::string& file, const std::vector<std::string>& place = {}) {
  try {
    HostPlacement p(file, place);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(HostPlacement, WithoutARigEveryCommandIsUnchanged) {
  const HostPlacement none;
  EXPECT_FALSE(none.active());
  const LaunchCommand c = none.launch("despin-twin", "/bin/despin-twin", {"--domain", "7"});
  EXPECT_EQ(c.path, "/bin/despin-twin");
  EXPECT_EQ(c.args, (std::vector<std::string>{"--domain", "7"}));
  EXPECT_EQ(none.host_of("despin-recorder"), "ground");  // the topology's placement
}

TEST(HostPlacement, FastDdsServicesGetTheirHostsNamespaceAndLanProfile) {
  const Rig rig;
  const HostPlacement p(rig.file, {});
  const LaunchCommand c = p.launch("despin-twin", "/bin/despin-twin", {"--dds-profile", "/loopback.xml", "--domain", "7"});
  EXPECT_NE(c.path.find("/ip"), std::string::npos);
  EXPECT_EQ(c.args, (std::vector<std::string>{"netns", "exec", "ns-a", "/bin/despin-twin", "--dds-profile",
                                              rig.dir + "/fo.xml", "--domain", "7", "--dds-allow-lan"}));
}

TEST(HostPlacement, TheCycloneRecorderGetsItsHostsCycloneProfile) {
  const Rig rig;
  const HostPlacement p(rig.file, {});
  const LaunchCommand c = p.launch("despin-recorder", "/bin/despin-recorder", {"-o", "f.mcap"});
  EXPECT_EQ(c.args, (std::vector<std::string>{"netns", "exec", "ns-b", "/usr/bin/env",
                                              "CYCLONEDDS_URI=file://" + rig.dir + "/cg.xml", "/bin/despin-recorder",
                                              "-o", "f.mcap"}));
}

TEST(HostPlacement, PlaceMovesOneProcess) {
  const Rig rig;
  const HostPlacement p(rig.file, {"despin-tracer=ground"});
  EXPECT_EQ(p.host_of("despin-tracer"), "ground");
  EXPECT_EQ(p.host_of("despin-twin"), "onboard");
  EXPECT_EQ(p.launch("despin-tracer", "/t", {}).args.at(2), "ns-b");
  EXPECT_EQ(p.describe({"despin-tracer"}), "despin-tracer@ground (ns-b)");
}

TEST(HostPlacement, BadRigsAreNamedByFileLineAndField) {
  EXPECT_NE(error_of(Rig("host moon netns=x\n").file).find("hosts.rig:4: host moon: not a host of the topology"),
            std::string::npos);
  EXPECT_NE(error_of(Rig("host onboard netns=x\n").file).find("hosts.rig:4: host onboard: address= is missing"),
            std::string::npos);
  EXPECT_NE(error_of(Rig("hots onboard\n").file).find("hosts.rig:4: 'hots'"), std::string::npos);
  EXPECT_NE(error_of(Rig("host ground netns=n colour=red\n").file).find("'colour=red'"), std::string::npos);
  EXPECT_NE(error_of(Rig().file, {"despin-tracer"}).find("expected PROCESS=HOST"), std::string::npos);
  EXPECT_NE(error_of(Rig().file, {"despin-tracer=moon"}).find("host moon is not in"), std::string::npos);
  EXPECT_NE(error_of(Rig().file, {"despin-laser=ground"}).find("despin-laser"), std::string::npos);
  EXPECT_NE(error_of("/nonexistent.rig").find("cannot read the rig file /nonexistent.rig"), std::string::npos);
}
