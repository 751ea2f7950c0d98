// DDS-Security for this process (docs/security.md): whether it is on, where
// the keys are, and which identity this process holds.
//
// - A process turns security on with --secure or LEGGED_DDS_SECURE=1 and
//   finds its files under --keys-dir (default $LEGGED_KEYS_DIR, else the
//   keys/ folder beside the configs/ directory, which `legged keys init`
//   fills).
// - configure_security() checks this identity's credentials before any DDS
//   participant exists (security_check.h) and, when they pass, makes them
//   the process's: every DdsContext created afterwards authenticates with
//   builtin.PKI-DH, is access-controlled by builtin.Access-Permissions and
//   protects its traffic with builtin.AES-GCM-GMAC. Call it once, at start,
//   before the first DdsContext::create; a process that never calls it (or
//   calls it with security off) is plain, as before.
#pragma once

#include <string>

#include "common/core/status.h"
#include "common/dds/security_identity.h"

namespace CLI {
class App;
}

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace legged::dds {

struct SecureOptions {
  bool secure = false;   // --secure; LEGGED_DDS_SECURE=1 turns it on too
  std::string keys_dir;  // --keys-dir; empty: default_keys_dir()
};

// Adds --secure and --keys-dir bound to `o`.
void add_secure_options(CLI::App& app, SecureOptions& o);

// True when LEGGED_DDS_SECURE is set to 1.
bool secure_from_env();

// $LEGGED_KEYS_DIR, else <config_dir>/../keys.
std::string default_keys_dir(const std::string& config_dir);

// The files of one identity under a keys directory (what keys init writes).
struct CredentialPaths {
  std::string identity_ca;     // ca/identity_ca.pem
  std::string permissions_ca;  // ca/permissions_ca.pem
  std::string governance;      // governance.p7s (S/MIME signed)
  std::string certificate;     // identities/<name>/cert.pem
  std::string private_key;     // identities/<name>/key.pem
  std::string permissions;     // identities/<name>/permissions.p7s (S/MIME signed)
};
CredentialPaths credential_paths(const std::string& keys_dir, const SecurityIdentity& identity);

struct SecuritySettings {
  bool enabled = false;
  SecurityIdentity identity;
  std::string keys_dir;  // the key set `paths` come from
  CredentialPaths paths;
};

// The settings every DdsContext of this process uses (off until configured).
const SecuritySettings& process_security();

// Resolves `o` (the flag or the environment; the keys directory), checks
// the identity's credentials and makes them the process's. Errors name
// the flag or file: "--secure: <file>: <what>".
Status configure_security(SecureOptions o, const std::string& config_dir, const SecurityIdentity& identity);

// configure_security() for a launcher, whose children are given the keys
// directory: resolves `o` in place (the flag or LEGGED_DDS_SECURE=1; the
// keys directory default_keys_dir() when empty, made absolute) and, when
// secure, checks `identity`'s credentials and makes them the process's.
Status configure_launcher_security(SecureOptions* o, const std::string& config_dir, const SecurityIdentity& identity);

// The process's key set as another identity, its credentials checked: for
// a participant of this process that plays another role (the launcher's
// live view reads as the monitor). A plain process gets plain settings.
Expected<SecuritySettings> security_as(const SecurityIdentity& identity);

// The participant properties that turn the builtin plugins on with `s`'s files.
void add_security_properties(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecuritySettings& s);

}  // namespace legged::dds
