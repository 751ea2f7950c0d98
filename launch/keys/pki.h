// The OpenSSL half of `legged keys init`: EC P-256 keys, a self-signed CA,
// certificates it issues, and S/MIME signatures (the clear-signed form
// `openssl smime -sign -text` writes, which Fast DDS's Access-Permissions
// verifies). Errors come back as Status naming what failed.
//
// Validity: from `not_before` (seconds since the epoch, UTC) for `days`
// days. Keys are written PEM, unencrypted, mode 0600.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "common/core/status.h"

namespace legged::keys {

// A key and its certificate, held in memory.
class Credential {
 public:
  Credential();
  ~Credential();
  Credential(Credential&&) noexcept;
  Credential& operator=(Credential&&) noexcept;

  // Writes the certificate (0644) and, if `key_path` is not empty, the key (0600).
  Status write(const std::string& cert_path, const std::string& key_path) const;

  struct Impl;
  std::unique_ptr<Impl> impl;
};

struct Validity {
  int64_t not_before_s = 0;  // seconds since the epoch
  int days = 90;
};

// A self-signed CA "CN=<common_name>,O=legged-league".
Expected<Credential> make_ca(const std::string& common_name, const Validity& v, uint64_t serial);

// A certificate "CN=<common_name>,O=legged-league" issued by `ca`.
Expected<Credential> issue(const Credential& ca, const std::string& common_name, const Validity& v,
                           uint64_t serial);

// `content` signed by `signer` as S/MIME (multipart/signed, text).
Expected<std::string> smime_sign(const std::string& content, const Credential& signer);

// "YYYY-MM-DDTHH:MM:SS" in UTC.
std::string iso_utc(int64_t epoch_s);

}  // namespace legged::keys
