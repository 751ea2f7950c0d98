// Checks one identity's DDS-Security files before a participant is made,
// so that bad credentials are refused at start with a message that says
// what is wrong (the plugins themselves only refuse the participant):
//
// - every file exists and parses (PEM certificates and key, S/MIME documents);
// - the certificate was issued by the identity CA and is valid now
//   (not expired, not yet valid), its subject is the identity's, and the
//   private key is the certificate's;
// - the governance and the permissions documents verify against the
//   permissions CA (an altered document, or one signed by another CA, fails);
// - the permissions hold a grant for the identity's subject, valid now.
//
// Returns Status::Ok() or an error "<file>: <what>".
#pragma once

#include <string>

#include "common/core/status.h"
#include "common/dds/security_identity.h"
#include "common/dds/security_settings.h"

namespace legged::dds {

Status check_credentials(const CredentialPaths& paths, const SecurityIdentity& identity);

}  // namespace legged::dds
