#include "security/guid_prefix.hpp"

#include <openssl/pem.h>
#include <openssl/sha.h>
#include <openssl/x509.h>

#include <cstdio>
#include <memory>

#include "security/identity_files.hpp"  // SecurityError

namespace despin::security {

GuidPrefix6 guid_prefix_of_subject_der(const std::uint8_t* der, std::size_t size) {
  std::uint8_t h[SHA256_DIGEST_LENGTH];
  SHA256(der, size, h);
  GuidPrefix6 p{};
  p[0] = static_cast<std::uint8_t>(0x80 | (h[0] >> 1));
  for (std::size_t i = 1; i < p.size(); ++i) p[i] = static_cast<std::uint8_t>((h[i - 1] << 7) | (h[i] >> 1));
  return p;
}

GuidPrefix6 guid_prefix_of_certificate(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "r"), &std::fclose);
  if (!f) throw SecurityError(path + ": cannot be read");
  std::unique_ptr<X509, void (*)(X509*)> cert(PEM_read_X509(f.get(), nullptr, nullptr, nullptr), &X509_free);
  if (!cert) throw SecurityError(path + ": not a PEM certificate");
  unsigned char* der = nullptr;
  const int n = i2d_X509_NAME(X509_get_subject_name(cert.get()), &der);
  if (n <= 0) throw SecurityError(path + ": its subject name cannot be encoded");
  const GuidPrefix6 p = guid_prefix_of_subject_der(der, static_cast<std::size_t>(n));
  OPENSSL_free(der);
  return p;
}

std::string to_hex(const GuidPrefix6& prefix) {
  std::string out;
  char b[3];
  for (const std::uint8_t v : prefix) {
    std::snprintf(b, sizeof b, "%02x", v);
    out += b;
  }
  return out;
}

}  // namespace despin::security
