#include "common/dds/security_check.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <ctime>
#include <filesystem>
#include <memory>

namespace legged::dds {

namespace {

template <typename T, void (*F)(T*)>
struct Deleter {
  void operator()(T* p) const { F(p); }
};
using X509Ptr = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using StorePtr = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreCtxPtr = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using BioPtr = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

BioPtr open_file(const std::string& path) { return BioPtr(BIO_new_file(path.c_str(), "r")); }

Expected<X509Ptr> read_cert(const std::string& path) {
  BioPtr bio = open_file(path);
  if (!bio) return Status::Error(path + ": cannot be read");
  X509Ptr cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) return Status::Error(path + ": not a PEM certificate");
  return cert;
}

std::string asn1_time_text(const ASN1_TIME* t) {
  BioPtr mem(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(mem.get(), t);
  char* data = nullptr;
  const long n = BIO_get_mem_data(mem.get(), &data);
  return std::string(data, static_cast<size_t>(n));
}

std::string subject_rfc2253(X509* cert) {
  BioPtr mem(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(mem.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB);
  char* data = nullptr;
  const long n = BIO_get_mem_data(mem.get(), &data);
  return std::string(data, static_cast<size_t>(n));
}

Status verify_cert(X509* cert, X509* ca, const std::string& cert_path, const std::string& ca_path) {
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  StoreCtxPtr ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr);
  if (X509_verify_cert(ctx.get()) == 1) return Status::Ok();
  const int err = X509_STORE_CTX_get_error(ctx.get());
  switch (err) {
    case X509_V_ERR_CERT_HAS_EXPIRED:
      return Status::Error(cert_path + ": the certificate expired on " + asn1_time_text(X509_get0_notAfter(cert)) +
                           " (run `legged keys init` again to rotate the keys)");
    case X509_V_ERR_CERT_NOT_YET_VALID:
      return Status::Error(cert_path + ": the certificate is not valid before " +
                           asn1_time_text(X509_get0_notBefore(cert)));
    case X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY:
    case X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT:
    case X509_V_ERR_CERT_SIGNATURE_FAILURE:
    case X509_V_ERR_DEPTH_ZERO_SELF_SIGNED_CERT:
      return Status::Error(cert_path + ": not issued by the identity CA " + ca_path +
                           " (a certificate of another CA?)");
    default:
      return Status::Error(cert_path + ": does not verify against " + ca_path + ": " +
                           X509_verify_cert_error_string(err));
  }
}

// The content of an S/MIME document signed by `ca`, or an error.
Expected<std::string> verified_content(const std::string& path, X509* ca, const std::string& ca_path) {
  BioPtr bio = open_file(path);
  if (!bio) return Status::Error(path + ": cannot be read");
  BIO* indata = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(bio.get(), &indata));
  BioPtr in(indata);
  if (!p7) return Status::Error(path + ": not an S/MIME signed document");
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), in.get(), out.get(), PKCS7_TEXT) != 1) {
    ERR_clear_error();
    return Status::Error(path + ": its signature does not verify against the permissions CA " + ca_path +
                         " (altered after signing, or signed by another CA)");
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<size_t>(n));
}

std::string utc_now_iso() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

std::string element_after(const std::string& text, size_t from, const std::string& tag) {
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  const size_t a = text.find(open, from);
  if (a == std::string::npos) return "";
  const size_t b = text.find(close, a);
  if (b == std::string::npos) return "";
  return text.substr(a + open.size(), b - a - open.size());
}

Status check_grant(const std::string& permissions, const std::string& path, const std::string& subject) {
  const size_t at = permissions.find("<subject_name>" + subject + "</subject_name>");
  if (at == std::string::npos) return Status::Error(path + ": no grant for subject '" + subject + "'");
  const std::string now = utc_now_iso();
  const std::string not_before = element_after(permissions, at, "not_before");
  const std::string not_after = element_after(permissions, at, "not_after");
  if (!not_before.empty() && now < not_before) {
    return Status::Error(path + ": the grant for '" + subject + "' is not valid before " + not_before);
  }
  if (!not_after.empty() && now > not_after) {
    return Status::Error(path + ": the grant for '" + subject + "' expired on " + not_after +
                         " (run `legged keys init` again)");
  }
  return Status::Ok();
}

}  // namespace

Status check_credentials(const CredentialPaths& p, const SecurityIdentity& identity) {
  for (const std::string* f :
       {&p.identity_ca, &p.permissions_ca, &p.governance, &p.certificate, &p.private_key, &p.permissions}) {
    if (!std::filesystem::exists(*f)) {
      return Status::Error(*f + ": no such file (create the keys with `legged keys init`)");
    }
  }
  auto identity_ca = read_cert(p.identity_ca);
  if (!identity_ca) return identity_ca.status();
  auto permissions_ca = read_cert(p.permissions_ca);
  if (!permissions_ca) return permissions_ca.status();
  auto cert = read_cert(p.certificate);
  if (!cert) return cert.status();
  if (Status s = verify_cert(cert->get(), identity_ca->get(), p.certificate, p.identity_ca); !s.ok()) return s;
  const std::string subject = subject_rfc2253(cert->get());
  if (subject != identity.subject_rfc2253()) {
    return Status::Error(p.certificate + ": the certificate is for '" + subject + "', not for identity '" +
                         identity.name() + "'");
  }
  {
    BioPtr bio = open_file(p.private_key);
    KeyPtr key(bio ? PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr) : nullptr);
    if (!key) return Status::Error(p.private_key + ": not a PEM private key");
    if (X509_check_private_key(cert->get(), key.get()) != 1) {
      ERR_clear_error();
      return Status::Error(p.private_key + ": not the private key of " + p.certificate);
    }
  }
  auto governance = verified_content(p.governance, permissions_ca->get(), p.permissions_ca);
  if (!governance) return governance.status();
  auto permissions = verified_content(p.permissions, permissions_ca->get(), p.permissions_ca);
  if (!permissions) return permissions.status();
  return check_grant(*permissions, p.permissions, subject);
}

}  // namespace legged::dds
