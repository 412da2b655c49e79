// Where a distributed run finds its DDS Security material when no --security-dir is given
// (docs/security.md, "Secure by default"): $DESPIN_PKI_DIR when set, else
// <directory of the running binary>/../etc/despin/pki — build/etc/despin/pki in the build
// tree, <prefix>/etc/despin/pki once installed. deploy/security/make-pki.sh writes there by
// default; deploy/quickstart.sh and `cmake --install` run it.
#pragma once

#include <string>

namespace despin::security {

// The default PKI directory (absolute); "" only when /proc/self/exe cannot be read.
std::string default_pki_dir();

// Throws SecurityError with one message (the path, how to make it, the --insecure way out)
// unless `dir` holds a CA certificate and a signed governance document.
void require_pki(const std::string& dir);

}  // namespace despin::security
