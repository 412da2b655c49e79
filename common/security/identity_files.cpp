#include "security/identity_files.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <filesystem>
#include <memory>

namespace despin::security {

namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using X509Ptr = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreCtx = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

std::string openssl_error() {
  const unsigned long e = ERR_get_error();
  ERR_clear_error();
  if (e == 0) return "unknown OpenSSL error";
  char buf[256];
  ERR_error_string_n(e, buf, sizeof buf);
  return buf;
}

Bio open_file(const std::string& path) {
  Bio b(BIO_new_file(path.c_str(), "r"));
  if (!b) throw SecurityError(path + ": cannot be read");
  return b;
}

X509Ptr read_certificate(const std::string& path) {
  X509Ptr c(PEM_read_bio_X509(open_file(path).get(), nullptr, nullptr, nullptr));
  if (!c) throw SecurityError(path + ": not a PEM certificate (" + openssl_error() + ")");
  return c;
}

Store store_of(X509* ca) {
  Store s(X509_STORE_new());
  if (!s || X509_STORE_add_cert(s.get(), ca) != 1) throw SecurityError("X509 store: " + openssl_error());
  return s;
}

// An S/MIME document (governance, permissions) whose signature must be the CA's.
void check_signed_document(const std::string& path, X509* ca, const IdentityFiles& f) {
  BIO* content = nullptr;
  Bio in = open_file(path);
  Pkcs7 p7(SMIME_read_PKCS7(in.get(), &content));
  Bio content_owner(content);
  if (!p7) throw SecurityError(path + ": not an S/MIME signed document (" + openssl_error() + ")");
  Store store = store_of(ca);
  Bio sink(BIO_new(BIO_s_null()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, sink.get(), PKCS7_TEXT) != 1) {
    throw SecurityError(path + ": its signature is not a valid signature of the CA " + f.ca + " (" +
                        openssl_error() + "); re-sign it with deploy/security/make-pki.sh");
  }
}

}  // namespace

IdentityFiles identity_files(const std::string& dir, const std::string& process) {
  namespace fs = std::filesystem;
  const fs::path root = fs::absolute(dir);
  if (!fs::is_directory(root)) {
    throw SecurityError("--security-dir " + dir + ": not a directory (make one with deploy/security/make-pki.sh)");
  }
  IdentityFiles f{process,
                  (root / "ca.pem").string(),
                  (root / "governance.p7s").string(),
                  (root / process / "cert.pem").string(),
                  (root / process / "key.pem").string(),
                  (root / process / "permissions.p7s").string()};
  for (const auto* p : {&f.ca, &f.governance, &f.certificate, &f.private_key, &f.permissions}) {
    if (!fs::is_regular_file(*p)) {
      throw SecurityError("--security-dir " + dir + ": " + *p + " is missing (identity of " + process +
                          "; deploy/security/make-pki.sh makes it)");
    }
  }
  return f;
}

void check_identity(const IdentityFiles& f) {
  X509Ptr ca = read_certificate(f.ca);
  X509Ptr cert = read_certificate(f.certificate);
  Store store = store_of(ca.get());
  StoreCtx ctx(X509_STORE_CTX_new());
  if (!ctx || X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr) != 1)
    throw SecurityError("X509 context: " + openssl_error());
  if (X509_verify_cert(ctx.get()) != 1) {
    const int err = X509_STORE_CTX_get_error(ctx.get());
    throw SecurityError("identity certificate " + f.certificate + " of " + f.process + " is refused: " +
                        X509_verify_cert_error_string(err) + " (checked against the CA " + f.ca +
                        "); issue a new one with deploy/security/make-pki.sh");
  }
  Key key(PEM_read_bio_PrivateKey(open_file(f.private_key).get(), nullptr, nullptr, nullptr));
  if (!key) throw SecurityError(f.private_key + ": not a PEM private key (" + openssl_error() + ")");
  if (X509_check_private_key(cert.get(), key.get()) != 1) {
    ERR_clear_error();
    throw SecurityError(f.private_key + " is not the key of " + f.certificate);
  }
  check_signed_document(f.governance, ca.get(), f);
  check_signed_document(f.permissions, ca.get(), f);
}

}  // namespace despin::security
