#include "common/dds/security_settings.h"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <filesystem>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "common/dds/security_check.h"

namespace legged::dds {

namespace {

SecuritySettings& settings() {
  static SecuritySettings s;
  return s;
}

std::string file_uri(const std::string& path) {
  return "file://" + std::filesystem::absolute(path).lexically_normal().string();
}

}  // namespace

void add_secure_options(CLI::App& app, SecureOptions& o) {
  app.add_flag("--secure", o.secure,
               "DDS-Security: authenticate, access-control and protect every DDS participant with the keys\n"
               "of --keys-dir (docs/security.md); LEGGED_DDS_SECURE=1 does the same");
  app.add_option("--keys-dir", o.keys_dir,
                 "with --secure: the keys `legged keys init` made (default $LEGGED_KEYS_DIR, else keys/ beside "
                 "configs/)");
}

bool secure_from_env() {
  const char* env = std::getenv("LEGGED_DDS_SECURE");
  return env && std::string(env) == "1";
}

std::string default_keys_dir(const std::string& config_dir) {
  if (const char* env = std::getenv("LEGGED_KEYS_DIR"); env && *env) return env;
  return (std::filesystem::path(config_dir).parent_path() / "keys").lexically_normal().string();
}

CredentialPaths credential_paths(const std::string& keys_dir, const SecurityIdentity& identity) {
  const std::filesystem::path d(keys_dir);
  const std::filesystem::path id = d / "identities" / identity.name();
  return {(d / "ca" / "identity_ca.pem").string(), (d / "ca" / "permissions_ca.pem").string(),
          (d / "governance.p7s").string(),         (id / "cert.pem").string(),
          (id / "key.pem").string(),               (id / "permissions.p7s").string()};
}

const SecuritySettings& process_security() { return settings(); }

Status configure_security(SecureOptions o, const std::string& config_dir, const SecurityIdentity& identity) {
  if (!o.secure && !secure_from_env()) return Status::Ok();
  if (o.keys_dir.empty()) o.keys_dir = default_keys_dir(config_dir.empty() ? std::string("configs") : config_dir);
  SecuritySettings s;
  s.enabled = true;
  s.identity = identity;
  s.keys_dir = o.keys_dir;
  s.paths = credential_paths(o.keys_dir, identity);
  if (Status st = check_credentials(s.paths, identity); !st.ok()) return Status::Error("--secure: " + st.message());
  settings() = s;
  return Status::Ok();
}

Status configure_launcher_security(SecureOptions* o, const std::string& config_dir, const SecurityIdentity& identity) {
  o->secure = o->secure || secure_from_env();
  if (!o->secure) return Status::Ok();
  if (o->keys_dir.empty()) o->keys_dir = default_keys_dir(config_dir);
  o->keys_dir = std::filesystem::absolute(o->keys_dir).string();
  return configure_security(*o, config_dir, identity);
}

Expected<SecuritySettings> security_as(const SecurityIdentity& identity) {
  SecuritySettings s = settings();
  if (!s.enabled) return s;
  s.identity = identity;
  s.paths = credential_paths(s.keys_dir, identity);
  if (Status st = check_credentials(s.paths, identity); !st.ok()) return Status::Error("--secure: " + st.message());
  return s;
}

void add_security_properties(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecuritySettings& s) {
  auto& props = qos.properties().properties();
  auto add = [&](const std::string& name, const std::string& value) { props.emplace_back(name, value); };
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add("dds.sec.auth.builtin.PKI-DH.identity_ca", file_uri(s.paths.identity_ca));
  add("dds.sec.auth.builtin.PKI-DH.identity_certificate", file_uri(s.paths.certificate));
  add("dds.sec.auth.builtin.PKI-DH.private_key", file_uri(s.paths.private_key));
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add("dds.sec.access.builtin.Access-Permissions.permissions_ca", file_uri(s.paths.permissions_ca));
  add("dds.sec.access.builtin.Access-Permissions.governance", file_uri(s.paths.governance));
  add("dds.sec.access.builtin.Access-Permissions.permissions", file_uri(s.paths.permissions));
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace legged::dds
