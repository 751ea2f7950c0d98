// The options every process of a match takes (worldsim, referee, robot):
// the DDS domain, the match seed, the configs/ directory and the DDS
// profile, with one meaning and one check everywhere. A process's own
// options struct derives from ProcessOptions.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

#include "common/config/config_paths.h"
#include "common/core/status.h"
#include "common/dds/dds_context.h"
#include "common/dds/security_settings.h"

namespace legged::dds {

struct ProcessOptions {
  int domain_id = 0;
  uint64_t seed = 1;
  std::string config_dir;   // empty: $LEGGED_CONFIG_DIR or the source tree's configs/
  std::string dds_profile;  // empty: $LEGGED_DDS_PROFILE or configs/dds/loopback.xml
  // How long a process waits, mid-match, for a peer that went silent (the
  // world for the referee's answer, the referee and the robots for the
  // world's next tick) before it gives up: long enough for the launcher to
  // restart the peer and for the peer to rebuild its state from its journal
  // (docs/reliability.md).
  int peer_timeout_s = 30;
  // Restarts of this process so far in this match (the launcher sets it);
  // 0 for the first start.
  int incarnation = 0;
  // DDS-Security (--secure, --keys-dir; security_settings.h).
  SecureOptions security;
};

inline void add_process_options(CLI::App& app, ProcessOptions& o) {
  app.add_option("--domain", o.domain_id, "DDS domain id (0..232)")->capture_default_str();
  app.add_option("--seed", o.seed, "match seed: every random draw derives from it")->capture_default_str();
  app.add_option("--config-dir", o.config_dir, "configs/ directory (default: the source tree's)");
  app.add_option("--dds-profile", o.dds_profile, "DDS XML profile (default: configs/dds/loopback.xml)");
  app.add_option("--peer-timeout-s", o.peer_timeout_s,
                 "longest wait, mid-match, for a silent peer (a restarted world or referee) before giving up")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
  app.add_option("--incarnation", o.incarnation,
                 "restarts of this process so far in this match (set by the launcher; 0: the first start)")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  add_secure_options(app, o.security);
}

// The DDS participant id for a process of a match: -1 (Fast DDS picks the
// lowest free one) for a first start, else restart_participant_id().
inline int participant_id_for(int slot, int incarnation) {
  return incarnation > 0 ? restart_participant_id(slot, incarnation) : -1;
}

// Checks the domain id and fills in the default directories.
inline Status resolve_process_options(ProcessOptions& o) {
  if (Status s = check_domain_id(o.domain_id); !s.ok()) return s;
  o.config_dir = config_dir(o.config_dir);
  if (o.dds_profile.empty()) o.dds_profile = default_profile_path(o.config_dir);
  return Status::Ok();
}

// With --secure (or LEGGED_DDS_SECURE=1): checks `identity`'s credentials
// and makes them this process's (security_settings.h). Call after
// resolve_process_options and before the participant is created.
inline Status configure_process_security(const ProcessOptions& o, const SecurityIdentity& identity) {
  return configure_security(o.security, o.config_dir, identity);
}

}  // namespace legged::dds
