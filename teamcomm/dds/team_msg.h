// msg::TeamMessage <-> teamcomm::TeamReport. The outgoing direction is a
// plain copy; the incoming one checks what only the wire can get wrong and
// refuses it with a cause (a fixed phrase, for the rate-limited log) and a
// detail. The content (NaN/inf, ranges, role and intention values) is the
// mailbox's check (TeamMailbox::accept, check_report), so a malformed
// report of a real teammate still counts as come (team_mailbox.h).
//
// PROVIDES: from_team_message refuses a robot id outside 0..5 and a team
//           octet other than 0/1 or other than the team of the robot id;
//           to_team_message.
#pragma once

#include <string>

#include "team.h"
#include "teamcomm/team_report.h"

namespace legged::teamcomm {

struct MessageFault {
  std::string cause;   // e.g. "robot id out of range"
  std::string detail;  // e.g. "robot id 9 is not 0..5"
};

bool from_team_message(const legged::msg::TeamMessage& m, TeamReport* out, MessageFault* fault);

void to_team_message(const TeamReport& r, legged::msg::TeamMessage* m);

}  // namespace legged::teamcomm
