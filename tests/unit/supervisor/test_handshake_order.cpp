// A secure run starts its services from the largest GUID prefix of their identities down
// (handshake_order.hpp), so that every newcomer begins the handshake towards the services
// already running. The identities are made with the openssl command under the subject names
// deploy/security/make-pki.sh gives them; their prefixes are the ones it printed (jitter
// f52071…, optimiser f491fc…, tracer d884a4…, twin c1f667…).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "handshake_order.hpp"

namespace fs = std::filesystem;
using namespace despin::services;

namespace {

class HandshakeOrderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("despin-handshake-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* f : {"ca.pem", "governance.p7s"}) std::ofstream(dir_ / f) << "x\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  void identity(const std::string& process, const std::string& cn) {
    const fs::path d = dir_ / process;
    fs::create_directories(d);
    for (const char* f : {"key.pem", "permissions.p7s"}) std::ofstream(d / f) << "x\n";
    const std::string cmd = "openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -keyout " +
                            (dir_ / (process + ".key")).string() + " -subj /C=NL/O=despin/CN=" + cn + " -days 1 -out " +
                            (d / "cert.pem").string() + " >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  fs::path dir_;
};

TEST_F(HandshakeOrderTest, ServicesStartFromTheLargestPrefixDown) {
  identity("despin-twin", "despin-twin-1");
  identity("despin-jitter", "despin-jitter");
  identity("despin-optimiser", "despin-optimiser");
  identity("despin-tracer", "despin-tracer");
  identity("despin", "despin");  // secure_start_order compares the supervisor's too
  const std::vector<std::string> topology_order{"despin-twin", "despin-jitter", "despin-optimiser", "despin-tracer"};
  const std::vector<std::string> expected{"despin-jitter", "despin-optimiser", "despin-tracer", "despin-twin"};
  EXPECT_EQ(handshake_start_order(topology_order, dir_.string()), expected);
  const ServiceStartOrder secure = secure_start_order(topology_order, dir_.string());
  EXPECT_EQ(secure.names, expected);
  EXPECT_EQ(secure.gap, kHandshakeStartGap);
  // Insecure: the group's own order, all at once.
  const ServiceStartOrder insecure = secure_start_order(topology_order, "");
  EXPECT_TRUE(insecure.names.empty());
  EXPECT_EQ(insecure.gap.count(), 0);
}

TEST_F(HandshakeOrderTest, ASupervisorIdentityThatSortsBelowAServiceIsSaid) {
  identity("despin-twin", "despin-twin-1");    // c1f667…
  identity("despin-jitter", "despin-jitter");  // f52071…
  identity("despin", "despin");                // fd23dd…: above both, as make-pki.sh makes it
  EXPECT_EQ(supervisor_handshake_warning({"despin-twin", "despin-jitter"}, dir_.string()), "");
  identity("despin", "despin-twin-1");         // c1f667…: below the jitter's, equal to the twin's
  const std::string w = supervisor_handshake_warning({"despin-twin", "despin-jitter"}, dir_.string());
  EXPECT_NE(w.find("smaller GUID prefix than despin-jitter's"), std::string::npos) << w;
  EXPECT_EQ(w.find("despin-twin"), std::string::npos) << w;  // an equal prefix is not above
}

TEST_F(HandshakeOrderTest, AMissingIdentityIsRefused) {
  identity("despin-twin", "despin-twin-1");
  EXPECT_ANY_THROW(handshake_start_order({"despin-twin", "despin-tracer"}, dir_.string()));
}

}  // namespace
