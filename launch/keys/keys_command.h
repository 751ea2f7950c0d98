// `legged keys init [--dir DIR] [--policy FILE] [--days N] [--not-before DATE]`:
// makes every DDS-Security file a secure match needs (docs/security.md).
//
// In DIR (default: security_settings.h's default keys directory):
//   ca/identity_ca.{pem,key}       the CA that issues the identities
//   ca/permissions_ca.{pem,key}    the CA that signs governance and permissions
//   governance.xml, governance.p7s the domain's rules, and the same signed (S/MIME)
//   identities/<name>/{cert.pem,key.pem,permissions.xml,permissions.p7s}
//                                  one per identity (dds::all_identities())
// from the policy (default configs/security/policy.yaml). Every run makes
// new CAs and keys (rotation: keys made before no longer verify); the new
// set is built beside DIR and replaces it whole. Certificates and grants
// are valid --days (default: the policy's validity_days) from --not-before
// (default: now). Exit 0 made, 2 bad input (nothing changed), 1 failed.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace legged::launch {

struct KeysOptions {
  std::string dir;
  std::string policy;
  std::string config_dir;
  int days = 0;            // 0: the policy's validity_days
  std::string not_before;  // YYYY-MM-DD (UTC); empty: now
};

// Adds the `init` subcommand and its options to `legged keys`.
void add_keys_options(CLI::App& sub, KeysOptions& o);

int run_keys(KeysOptions o);

}  // namespace legged::launch
