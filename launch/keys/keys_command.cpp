#include "launch/keys/keys_command.h"

#include <CLI/CLI.hpp>

#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/dds/security_identity.h"
#include "common/dds/security_settings.h"
#include "launch/command_configs.h"
#include "launch/keys/pki.h"
#include "launch/keys/security_documents.h"
#include "launch/keys/security_policy.h"

namespace legged::launch {

namespace fs = std::filesystem;

void add_keys_options(CLI::App& sub, KeysOptions& o) {
  sub.require_subcommand(1);
  CLI::App* init = sub.add_subcommand(
      "init",
      "make a CA, an identity (certificate and key) per role of a match, and the governance and\n"
      "permissions documents signed by the permissions CA, from the security policy. Running it\n"
      "again makes new keys (rotation); the old ones stop verifying.");
  init->add_option("--dir", o.dir, "where to write the keys (default $LEGGED_KEYS_DIR, else keys/ beside configs/)");
  init->add_option("--policy", o.policy, "the policy (default configs/security/policy.yaml)");
  add_config_dir_option(*init, &o.config_dir);
  init->add_option("--days", o.days, "validity of certificates and grants in days (default: the policy's)")
      ->check(CLI::Range(1, 3650));
  init->add_option("--not-before", o.not_before, "start of validity, YYYY-MM-DD in UTC (default: now)");
}

namespace {

Expected<int64_t> parse_date(const std::string& s) {
  std::tm tm{};
  const char* end = strptime(s.c_str(), "%Y-%m-%d", &tm);
  if (!end || *end != '\0') return Status::Error("--not-before: '" + s + "' is not a date YYYY-MM-DD");
  return static_cast<int64_t>(timegm(&tm));
}

Status write_text(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  f.close();
  if (!f) return Status::Error(path.string() + ": cannot be written");
  return Status::Ok();
}

// Builds the whole key set in `dir` (which must be empty).
Status make_keys(const fs::path& dir, const keys::SecurityPolicy& policy, const keys::Validity& v) {
  std::error_code ec;
  for (const char* sub : {"ca", "identities"}) {
    fs::create_directories(dir / sub, ec);
    if (ec) return Status::Error((dir / sub).string() + ": " + ec.message());
  }
  chmod((dir / "ca").c_str(), 0700);
  std::mt19937_64 serials(std::random_device{}());
  auto identity_ca = keys::make_ca("legged-league identity CA", v, serials());
  if (!identity_ca) return identity_ca.status();
  auto permissions_ca = keys::make_ca("legged-league permissions CA", v, serials());
  if (!permissions_ca) return permissions_ca.status();
  if (Status s = identity_ca->write((dir / "ca/identity_ca.pem").string(), (dir / "ca/identity_ca.key").string());
      !s.ok()) {
    return s;
  }
  if (Status s =
          permissions_ca->write((dir / "ca/permissions_ca.pem").string(), (dir / "ca/permissions_ca.key").string());
      !s.ok()) {
    return s;
  }
  const std::string governance = keys::governance_xml(policy);
  auto signed_governance = keys::smime_sign(governance, *permissions_ca);
  if (!signed_governance) return signed_governance.status();
  if (Status s = write_text(dir / "governance.xml", governance); !s.ok()) return s;
  if (Status s = write_text(dir / "governance.p7s", *signed_governance); !s.ok()) return s;

  const std::string not_before = keys::iso_utc(v.not_before_s);
  const std::string not_after = keys::iso_utc(v.not_before_s + int64_t{v.days} * 86400);
  for (const auto& id : dds::all_identities()) {
    const fs::path d = dir / "identities" / id.name();
    fs::create_directories(d, ec);
    if (ec) return Status::Error(d.string() + ": " + ec.message());
    chmod(d.c_str(), 0700);
    auto cred = keys::issue(*identity_ca, id.name(), v, serials());
    if (!cred) return cred.status();
    if (Status s = cred->write((d / "cert.pem").string(), (d / "key.pem").string()); !s.ok()) return s;
    const std::string permissions = keys::permissions_xml(policy, id, not_before, not_after);
    auto signed_permissions = keys::smime_sign(permissions, *permissions_ca);
    if (!signed_permissions) return signed_permissions.status();
    if (Status s = write_text(d / "permissions.xml", permissions); !s.ok()) return s;
    if (Status s = write_text(d / "permissions.p7s", *signed_permissions); !s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace

int run_keys(KeysOptions o) {
  o.config_dir = config_dir(o.config_dir);
  if (o.dir.empty()) o.dir = dds::default_keys_dir(o.config_dir);
  if (o.policy.empty()) o.policy = o.config_dir + "/security/policy.yaml";
  auto policy = keys::load_security_policy(o.policy);
  if (!policy) return cli::fail(policy.status());
  keys::Validity v;
  v.days = o.days > 0 ? o.days : policy->validity_days;
  v.not_before_s = std::chrono::duration_cast<std::chrono::seconds>(
                       std::chrono::system_clock::now().time_since_epoch())
                       .count();
  if (!o.not_before.empty()) {
    auto t = parse_date(o.not_before);
    if (!t) return cli::fail(t.status());
    v.not_before_s = *t;
  }
  const fs::path dir = fs::absolute(o.dir).lexically_normal();
  const fs::path fresh = dir.string() + ".new";
  const fs::path old = dir.string() + ".old";
  std::error_code ec;
  fs::remove_all(fresh, ec);
  fs::remove_all(old, ec);
  fs::create_directories(fresh, ec);
  if (ec) return cli::fail("--dir: cannot create " + fresh.string() + ": " + ec.message());
  chmod(fresh.c_str(), 0700);
  if (Status s = make_keys(fresh, *policy, v); !s.ok()) {
    fs::remove_all(fresh, ec);
    return cli::fail(s, cli::kExitFailed);
  }
  // The policy the documents were made from, byte for byte: ./run makes the
  // keys again when configs/security/policy.yaml no longer equals it.
  fs::copy_file(o.policy, fresh / "policy.yaml", ec);
  if (ec) {
    fs::remove_all(fresh, ec);
    return cli::fail("--policy: cannot copy " + o.policy + " into the keys: " + ec.message(), cli::kExitFailed);
  }
  if (fs::exists(dir)) fs::rename(dir, old, ec);
  if (!ec) fs::rename(fresh, dir, ec);
  if (ec) return cli::fail("--dir: cannot put the new keys in place at " + dir.string() + ": " + ec.message(),
                           cli::kExitFailed);
  fs::remove_all(old, ec);
  std::fprintf(stderr, "keys: %zu identities in %s, valid %s .. %s (UTC)\n", dds::all_identities().size(),
               dir.c_str(), keys::iso_utc(v.not_before_s).c_str(),
               keys::iso_utc(v.not_before_s + int64_t{v.days} * 86400).c_str());
  return cli::kExitOk;
}

}  // namespace legged::launch
