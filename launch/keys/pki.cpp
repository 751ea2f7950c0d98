#include "launch/keys/pki.h"

#include <openssl/bio.h>
#include <openssl/ec.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <sys/stat.h>

#include <cstdio>
#include <ctime>

#include "common/dds/security_identity.h"

namespace legged::keys {

struct Credential::Impl {
  EVP_PKEY* key = nullptr;
  X509* cert = nullptr;
  ~Impl() {
    EVP_PKEY_free(key);
    X509_free(cert);
  }
};

Credential::Credential() : impl(std::make_unique<Impl>()) {}
Credential::~Credential() = default;
Credential::Credential(Credential&&) noexcept = default;
Credential& Credential::operator=(Credential&&) noexcept = default;

namespace {

std::string openssl_error(const std::string& what) {
  const unsigned long e = ERR_get_error();
  char buf[256] = {0};
  if (e) ERR_error_string_n(e, buf, sizeof buf);
  ERR_clear_error();
  return what + (e ? std::string(": ") + buf : std::string());
}

EVP_PKEY* new_ec_key() {
  EVP_PKEY_CTX* ctx = EVP_PKEY_CTX_new_id(EVP_PKEY_EC, nullptr);
  EVP_PKEY* key = nullptr;
  if (ctx && EVP_PKEY_keygen_init(ctx) == 1 && EVP_PKEY_CTX_set_ec_paramgen_curve_nid(ctx, NID_X9_62_prime256v1) == 1 &&
      EVP_PKEY_CTX_set_ec_param_enc(ctx, OPENSSL_EC_NAMED_CURVE) == 1) {
    EVP_PKEY_keygen(ctx, &key);
  }
  EVP_PKEY_CTX_free(ctx);
  return key;
}

bool set_name(X509_NAME* name, const std::string& common_name) {
  return X509_NAME_add_entry_by_txt(name, "O", MBSTRING_UTF8,
                                    reinterpret_cast<const unsigned char*>(dds::SecurityIdentity::kOrganisation), -1,
                                    -1, 0) == 1 &&
         X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8,
                                    reinterpret_cast<const unsigned char*>(common_name.c_str()), -1, -1, 0) == 1;
}

bool add_ext(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (!ext) return false;
  const bool ok = X509_add_ext(cert, ext, -1) == 1;
  X509_EXTENSION_free(ext);
  return ok;
}

// A certificate for `key`, subject `common_name`, signed by `issuer_key`
// (and named by `issuer`, or self-signed when null).
Expected<Credential> make_cert(EVP_PKEY* key, const std::string& common_name, const Validity& v, uint64_t serial,
                               X509* issuer, EVP_PKEY* issuer_key, bool is_ca) {
  Credential c;
  c.impl->key = key;
  X509* cert = X509_new();
  c.impl->cert = cert;
  const time_t start = static_cast<time_t>(v.not_before_s);
  const bool ok =
      cert && X509_set_version(cert, 2) == 1 && ASN1_INTEGER_set_uint64(X509_get_serialNumber(cert), serial) == 1 &&
      X509_time_adj_ex(X509_getm_notBefore(cert), 0, 0, const_cast<time_t*>(&start)) &&
      X509_time_adj_ex(X509_getm_notAfter(cert), v.days, 0, const_cast<time_t*>(&start)) &&
      X509_set_pubkey(cert, key) == 1 && set_name(X509_get_subject_name(cert), common_name) &&
      X509_set_issuer_name(cert, issuer ? X509_get_subject_name(issuer) : X509_get_subject_name(cert)) == 1 &&
      add_ext(cert, issuer ? issuer : cert, NID_basic_constraints, is_ca ? "critical,CA:TRUE" : "critical,CA:FALSE") &&
      add_ext(cert, issuer ? issuer : cert, NID_key_usage,
              is_ca ? "critical,keyCertSign,cRLSign,digitalSignature" : "critical,digitalSignature,keyAgreement") &&
      add_ext(cert, issuer ? issuer : cert, NID_subject_key_identifier, "hash") &&
      X509_sign(cert, issuer_key, EVP_sha256()) > 0;
  if (!ok) return Status::Error(openssl_error("keys: cannot make the certificate of " + common_name));
  return c;
}

}  // namespace

Status Credential::write(const std::string& cert_path, const std::string& key_path) const {
  FILE* f = std::fopen(cert_path.c_str(), "w");
  if (!f) return Status::Error(cert_path + ": cannot be written");
  const bool cert_ok = PEM_write_X509(f, impl->cert) == 1;
  std::fclose(f);
  if (!cert_ok) return Status::Error(openssl_error(cert_path + ": cannot write the certificate"));
  if (key_path.empty()) return Status::Ok();
  const mode_t old = umask(077);
  f = std::fopen(key_path.c_str(), "w");
  umask(old);
  if (!f) return Status::Error(key_path + ": cannot be written");
  chmod(key_path.c_str(), 0600);
  const bool key_ok = PEM_write_PrivateKey(f, impl->key, nullptr, nullptr, 0, nullptr, nullptr) == 1;
  std::fclose(f);
  if (!key_ok) return Status::Error(openssl_error(key_path + ": cannot write the key"));
  return Status::Ok();
}

Expected<Credential> make_ca(const std::string& common_name, const Validity& v, uint64_t serial) {
  EVP_PKEY* key = new_ec_key();
  if (!key) return Status::Error(openssl_error("keys: cannot make an EC P-256 key"));
  return make_cert(key, common_name, v, serial, nullptr, key, true);
}

Expected<Credential> issue(const Credential& ca, const std::string& common_name, const Validity& v, uint64_t serial) {
  EVP_PKEY* key = new_ec_key();
  if (!key) return Status::Error(openssl_error("keys: cannot make an EC P-256 key"));
  return make_cert(key, common_name, v, serial, ca.impl->cert, ca.impl->key, false);
}

Expected<std::string> smime_sign(const std::string& content, const Credential& signer) {
  BIO* in = BIO_new_mem_buf(content.data(), static_cast<int>(content.size()));
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  PKCS7* p7 = in ? PKCS7_sign(signer.impl->cert, signer.impl->key, nullptr, in, flags) : nullptr;
  BIO* out = BIO_new(BIO_s_mem());
  const bool ok = p7 && out && SMIME_write_PKCS7(out, p7, in, flags) == 1;
  std::string text;
  if (ok) {
    char* data = nullptr;
    const long n = BIO_get_mem_data(out, &data);
    text.assign(data, static_cast<size_t>(n));
  }
  PKCS7_free(p7);
  BIO_free(in);
  BIO_free(out);
  if (!ok) return Status::Error(openssl_error("keys: cannot sign a document (S/MIME)"));
  return text;
}

std::string iso_utc(int64_t epoch_s) {
  const time_t t = static_cast<time_t>(epoch_s);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

}  // namespace legged::keys
