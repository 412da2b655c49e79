// The GUID prefix of a secure participant from its certificate (security/guid_prefix.hpp). The
// expected values are what deploy/security/make-pki.sh printed for the same subjects: it
// computes them with the openssl tool (asn1parse, dgst), so this checks one implementation of the
// DDS Security derivation against another. Keys differ from run to run; the prefix depends on
// the subject name alone.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "security/guid_prefix.hpp"
#include "security/identity_files.hpp"

using namespace despin::security;
namespace fs = std::filesystem;

namespace {

class GuidPrefixTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("despin-guidprefix-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string cert(const std::string& name, const std::string& subject) {
    const std::string out = (dir_ / (name + ".pem")).string();
    const std::string cmd = "openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -keyout " +
                            (dir_ / (name + ".key")).string() + " -subj " + subject + " -days 1 -out " + out +
                            " >/dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return out;
  }
  fs::path dir_;
};

TEST_F(GuidPrefixTest, ThePrefixOfACertificateIsMakePkisForItsSubject) {
  EXPECT_EQ(to_hex(guid_prefix_of_certificate(cert("despin", "/C=NL/O=despin/CN=despin"))), "fd23dde527cc");
  EXPECT_EQ(to_hex(guid_prefix_of_certificate(cert("twin", "/C=NL/O=despin/CN=despin-twin-1"))), "c1f66777e7de");
  EXPECT_EQ(to_hex(guid_prefix_of_certificate(cert("console", "/C=NL/O=despin/CN=despin-console"))), "8dbdd6922a10");
  // The first bit is always set: 0x80 | the hash's first 7 bits.
  EXPECT_GE(guid_prefix_of_certificate(cert("x", "/CN=x"))[0], 0x80);
}

TEST_F(GuidPrefixTest, AMissingOrBadCertificateIsRefusedNamingIt) {
  const std::string missing = (dir_ / "none.pem").string();
  EXPECT_THROW(
      {
        try {
          guid_prefix_of_certificate(missing);
        } catch (const SecurityError& e) {
          EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
          throw;
        }
      },
      SecurityError);
  const std::string junk = (dir_ / "junk.pem").string();
  ASSERT_EQ(std::system(("echo not-a-certificate > " + junk).c_str()), 0);
  EXPECT_THROW(guid_prefix_of_certificate(junk), SecurityError);
}

}  // namespace
