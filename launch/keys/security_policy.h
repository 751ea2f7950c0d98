// The DDS-Security policy (configs/security/policy.yaml, docs/security.md):
// how each topic is protected and what each identity may publish and
// subscribe to. Pure data and a strict loader; security_documents.h turns
// it into the governance and permissions XML.
//
// - `identities` must name exactly the identities of
//   dds::all_identities(), with one entry "robot" standing for all six
//   robots: in its rules "${robot}" becomes the robot's partition ("red-1")
//   and "${team}" its team ("red").
// - Each rule (one list item) becomes its own allow_rule, so that its
//   partitions bind to its topics only (Fast DDS checks a writer's
//   partitions against every criterion of the rule that names its topic).
// - Unknown keys, a protection other than none/sign/encrypt, a missing
//   identity or a rule without topics are errors naming the key.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "common/core/status.h"
#include "common/dds/security_identity.h"

namespace legged::keys {

enum class Protection { kNone, kSign, kEncrypt };
const char* protection_xml(Protection p);  // NONE, SIGN, ENCRYPT

struct TopicProtection {
  std::string topic;  // a topic expression (fnmatch pattern)
  Protection data = Protection::kEncrypt;
  Protection metadata = Protection::kSign;
  std::string why;
};

struct AccessRule {
  std::vector<std::string> topics;
  std::vector<std::string> partitions;  // empty: the default partition only
};

struct IdentityGrant {
  std::vector<AccessRule> publish;
  std::vector<AccessRule> subscribe;
};

struct SecurityPolicy {
  int validity_days = 90;
  int domain_min = 0;
  int domain_max = 232;
  Protection discovery = Protection::kEncrypt;
  Protection liveliness = Protection::kSign;
  std::vector<TopicProtection> topics;  // first match wins
  // By identity name as in the file ("world", "robot", ...).
  std::map<std::string, IdentityGrant> identities;

  // The grant of one identity, with a robot's ${robot}/${team} filled in.
  IdentityGrant grant_for(const dds::SecurityIdentity& identity) const;
};

Expected<SecurityPolicy> load_security_policy(const std::string& path);

}  // namespace legged::keys
