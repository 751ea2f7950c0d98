// The DDS-Security XML documents of a policy (OMG DDS-Security 1.1, the
// format Fast DDS's builtin.Access-Permissions reads), before signing:
//
// - governance_xml(): one domain rule for the policy's domains: no
//   unauthenticated participants, join access control on, discovery and
//   liveliness protected as the policy says, and one topic rule per topic
//   entry (read and write access control on every topic).
// - permissions_xml(): one grant for the identity's certificate subject,
//   valid from `not_before` to `not_after` (UTC, "YYYY-MM-DDTHH:MM:SS"),
//   one allow_rule per policy rule, default DENY.
#pragma once

#include <string>

#include "common/dds/security_identity.h"
#include "launch/keys/security_policy.h"

namespace legged::keys {

std::string governance_xml(const SecurityPolicy& policy);
std::string permissions_xml(const SecurityPolicy& policy, const dds::SecurityIdentity& identity,
                            const std::string& not_before, const std::string& not_after);

}  // namespace legged::keys
