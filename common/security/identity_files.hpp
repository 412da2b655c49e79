// The DDS Security files of one process in a directory made by deploy/security/make-pki.sh
// (docs/security.md): DIR/ca.pem, DIR/governance.p7s and DIR/<process>/{cert.pem, key.pem,
// permissions.p7s}. Both vendors' plugins refuse a bad file with a log line and a failed
// participant creation; despin checks first so that the service stops with one clear message
// naming the file and what is wrong with it.
#pragma once

#include <stdexcept>
#include <string>

namespace despin::security {

class SecurityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct IdentityFiles {
  std::string process;      // topology process name: "despin-twin"
  std::string ca;           // identity CA = permissions CA (absolute paths)
  std::string governance;   // S/MIME signed by the CA
  std::string certificate;  // the process's identity, issued by the CA
  std::string private_key;  // its key (0600)
  std::string permissions;  // S/MIME signed by the CA
};

// The files of `process` under `dir`; throws SecurityError naming the first one missing.
IdentityFiles identity_files(const std::string& dir, const std::string& process);

// Throws SecurityError unless, now: the certificate verifies against the CA (signature,
// not expired, not yet valid), the private key is the certificate's, and governance and
// permissions carry a valid S/MIME signature of the CA.
void check_identity(const IdentityFiles& files);

}  // namespace despin::security
