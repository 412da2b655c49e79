// The start-up check of a process's DDS Security files (security/identity_files.hpp): a good
// identity passes; a missing file, an expired certificate, a certificate of another CA, the
// wrong key and a document signed by another CA each give their own message. The files are
// made with the openssl command, as deploy/security/make-pki.sh makes them.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "security/identity_files.hpp"

using namespace despin::security;
namespace fs = std::filesystem;

namespace {

void sh(const std::string& cmd) {
  ASSERT_EQ(std::system(("set -e; " + cmd + " >/dev/null 2>&1").c_str()), 0) << cmd;
}

class IdentityFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("despin-idfiles-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "p");
    const std::string d = dir_.string();
    const std::string ec = "-newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes";
    sh("cd " + d + "; openssl req -x509 " + ec + " -keyout ca.key -subj /CN=ca -days 30 -out ca.pem");
    sh("cd " + d + "; openssl req -x509 " + ec + " -keyout rogue.key -subj /CN=ca -days 30 -out rogue.pem");
    sh("cd " + d + "; openssl req -new " + ec + " -keyout p/key.pem -subj /CN=p -out p.csr");
    issue("ca", 30);
    sh("cd " + d + "; echo '<dds/>' > doc.xml");
    sign("governance.p7s", "ca");
    sign("p/permissions.p7s", "ca");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void issue(const std::string& ca, int days) {
    sh("cd " + dir_.string() + "; openssl x509 -req -in p.csr -CA " + ca + ".pem -CAkey " + ca +
       ".key -CAcreateserial -days " + std::to_string(days) + " -out p/cert.pem");
  }
  void sign(const std::string& out, const std::string& ca) {
    sh("cd " + dir_.string() + "; openssl smime -sign -in doc.xml -text -out " + out + " -signer " + ca +
       ".pem -inkey " + ca + ".key");
  }
  std::string check_message() {
    try {
      check_identity(identity_files(dir_.string(), "p"));
    } catch (const SecurityError& e) {
      return e.what();
    }
    return "(accepted)";
  }

  fs::path dir_;
};

}  // namespace

TEST_F(IdentityFilesTest, AGoodIdentityPasses) { EXPECT_EQ(check_message(), "(accepted)"); }

TEST_F(IdentityFilesTest, AMissingFileIsNamed) {
  fs::remove(dir_ / "p" / "permissions.p7s");
  EXPECT_NE(check_message().find("permissions.p7s is missing"), std::string::npos) << check_message();
  EXPECT_THROW(identity_files((dir_ / "nowhere").string(), "p"), SecurityError);
}

TEST_F(IdentityFilesTest, AnExpiredCertificateIsRefused) {
  issue("ca", -1);
  EXPECT_NE(check_message().find("is refused: certificate has expired"), std::string::npos) << check_message();
}

TEST_F(IdentityFilesTest, ACertificateOfAnotherCaIsRefused) {
  issue("rogue", 30);
  EXPECT_NE(check_message().find("is refused: certificate signature failure"), std::string::npos) << check_message();
}

TEST_F(IdentityFilesTest, TheWrongKeyIsRefused) {
  fs::copy_file(dir_ / "rogue.key", dir_ / "p" / "key.pem", fs::copy_options::overwrite_existing);
  EXPECT_NE(check_message().find("is not the key of"), std::string::npos) << check_message();
}

TEST_F(IdentityFilesTest, ADocumentSignedByAnotherCaIsRefused) {
  sign("governance.p7s", "rogue");
  EXPECT_NE(check_message().find("governance.p7s: its signature is not a valid signature of the CA"), std::string::npos)
      << check_message();
}
