// DDS-Security credentials that must be refused at start, before any
// participant exists, with "error: ..." and exit 2: a permissions document
// altered after signing, a certificate of another CA, an expired
// certificate, missing keys; and `legged keys init` itself: a bad policy
// is refused, and a second run rotates the keys (the old ones stop
// verifying).
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/integration/process_runner.h"
#include "tests/integration/security_support.h"

namespace legged::itest {
namespace {

namespace fs = std::filesystem;

RunResult start_secure(const std::vector<std::string>& argv, const std::string& keys) {
  std::vector<std::string> a = argv;
  for (const std::string& s : {std::string("--secure"), std::string("--keys-dir"), keys}) a.push_back(s);
  return run_binary(a, std::chrono::seconds(30));
}

TEST(SecurityStart, PermissionsAlteredAfterSigningAreRefused) {
  const std::string keys = fresh_dir("sec_altered") + "/keys";
  make_keys(keys);
  const std::string p7s = keys + "/identities/referee/permissions.p7s";
  std::string text = read_text(p7s);
  const size_t at = text.find("<default>DENY</default>");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 23, "<default>ALLOW</default>");
  write_text(p7s, text);
  const RunResult r = start_secure({"referee", "--domain", std::to_string(test_domain(0)), "--half", "1"}, keys);
  expect_bad_input(r, "permissions.p7s: its signature does not verify");
}

TEST(SecurityStart, CertificateOfAnotherCaIsRefused) {
  const std::string dir = fresh_dir("sec_foreign");
  make_keys(dir + "/ours");
  make_keys(dir + "/theirs");
  for (const char* f : {"cert.pem", "key.pem"}) {
    fs::copy_file(dir + "/theirs/identities/robot-red-1/" + f, dir + "/ours/identities/robot-red-1/" + f,
                  fs::copy_options::overwrite_existing);
  }
  const RunResult r =
      start_secure({"robot", "--domain", std::to_string(test_domain(0)), "--team", "red", "--player", "1"},
                   dir + "/ours");
  expect_bad_input(r, "not issued by the identity CA");
}

TEST(SecurityStart, ExpiredCertificateIsRefused) {
  const std::string keys = fresh_dir("sec_expired") + "/keys";
  make_keys(keys, {"--not-before", "2020-01-01", "--days", "1"});
  const RunResult r = start_secure({"worldsim", "--domain", std::to_string(test_domain(0))}, keys);
  expect_bad_input(r, "the certificate expired on");
}

TEST(SecurityStart, MissingKeysAreRefusedByEveryEntryPoint) {
  const std::string none = fresh_dir("sec_missing") + "/no-keys";
  expect_bad_input(start_secure({"legged", "match", "--half", "1", "--quiet"}, none), "no such file");
  expect_bad_input(start_secure({"legged", "ref", "--domain", "3", "status"}, none), "no such file");
  expect_bad_input(start_secure({"legged", "tournament", "--half", "1", "--quiet"}, none), "no such file");
  expect_bad_input(start_secure({"worldsim", "--domain", "3"}, none), "no such file");
}

TEST(SecurityStart, KeysInitRotatesTheKeys) {
  const std::string dir = fresh_dir("sec_rotate");
  const std::string keys = dir + "/keys", op = keys + "/identities/operator/";
  make_keys(keys);
  const std::string first = read_text(op + "cert.pem");
  fs::copy_file(op + "cert.pem", dir + "/old-cert.pem");
  fs::copy_file(op + "key.pem", dir + "/old-key.pem");
  make_keys(keys);
  EXPECT_NE(read_text(op + "cert.pem"), first);
  // The new set is accepted (no referee answers on this domain: exit 1,
  // not a refusal); the old certificate no longer verifies against it.
  const std::vector<std::string> status{"legged", "ref", "--domain", std::to_string(test_domain(0)), "--timeout-s",
                                        "1", "status"};
  const RunResult fresh = start_secure(status, keys);
  EXPECT_EQ(fresh.exit_code, 1) << fresh.err;
  EXPECT_EQ(fresh.err.find("error: ref: --secure"), std::string::npos) << fresh.err;
  fs::copy_file(dir + "/old-cert.pem", op + "cert.pem", fs::copy_options::overwrite_existing);
  fs::copy_file(dir + "/old-key.pem", op + "key.pem", fs::copy_options::overwrite_existing);
  expect_bad_input(start_secure(status, keys), "not issued by the identity CA");
}

TEST(SecurityStart, BadPolicyIsRefused) {
  const std::string dir = fresh_dir("sec_policy");
  write_text(dir + "/policy.yaml", "validity_days: 30\ntopics: []\nidentities: {}\nwho_may_cheat: everyone\n");
  const RunResult r =
      run_binary({"legged", "keys", "init", "--dir", dir + "/keys", "--policy", dir + "/policy.yaml"},
                 std::chrono::seconds(30));
  expect_bad_input(r, "who_may_cheat: unknown key");
  EXPECT_FALSE(fs::exists(dir + "/keys"));
}

}  // namespace
}  // namespace legged::itest
