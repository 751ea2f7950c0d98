// The delivery policy of team messages (docs/teamcomm.md), pure: no DDS, no
// clock. One TeamMailbox per robot holds what its teammates reported.
//
// REQUIRES: reports in the order each teammate sent them (the transport's
//           per-writer order); the robot's own id; the team's TeamcommDef
//           and the field (for the "far outside the field" check).
// PROVIDES:
//   - the send rule: a robot reports at ticks where
//     (tick + player) % send_every_ticks == 0 (is_send_tick), staggered so
//     the three teammates do not all send at the same tick;
//   - accept(report): refuses, with a Refusal naming the cause, a report
//     from the other team, from the owner itself, with a player outside
//     1..3, with a NaN/inf field, a field out of range (confidence outside
//     0..1000, pose or ball far outside the field, negative ball age), or
//     not newer than the newest report held from that teammate;
//   - deliver(tick): per teammate the newest accepted report made strictly
//     before `tick` (a report of tick t is usable from t+1) and at most
//     stale_after_ticks old, ordered by player;
//   - missing(tick, active): the teammates whose report of their latest send
//     tick before `tick` has not come yet, so the robot knows whom to wait for
//     before it runs tick `tick` (the determinism rule). A teammate's report
//     refused for its content (NaN, out of range) still counts as come: the
//     teammate did send, the report is just not delivered. A teammate the
//     robot gave up waiting for is marked silent and not waited for again
//     until a report of it comes.
// The same reports accepted in the same order give the same deliveries.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "teamcomm/teamcomm_def.h"
#include "common/core/robot_id.h"
#include "common/field/field_model.h"
#include "teamcomm/team_report.h"

namespace legged::teamcomm {

enum class Refusal : uint8_t {
  kNone = 0,
  kOtherTeam,
  kFromSelf,
  kBadPlayer,
  kNotFinite,
  kOutOfRange,
  kNotNewer,
};
constexpr int kRefusalCount = 7;

// "other team", "from itself", ... for log lines.
const char* refusal_name(Refusal r);

struct MailboxPolicy {
  int send_every_ticks = 5;
  int stale_after_ticks = 25;
  double max_abs_x_m = 2.5;     // positions beyond these are "far outside the field"
  double max_abs_y_m = 2.0;

  // The team's rates, and the field's half extents plus `margin_m`.
  static MailboxPolicy from(const TeamcommDef& def, const FieldModel& field, double margin_m = 1.0);
};

// Whether `player` sends at `tick` (ticks before 0 never send).
bool is_send_tick(int64_t tick, int player, int send_every_ticks);

// The newest send tick of `player` strictly before `tick`; -1 when none.
int64_t last_send_tick_before(int64_t tick, int player, int send_every_ticks);

// Whether a robot that last ran its cycle at `last_cycled_tick` and now runs
// `tick` sends: when a send tick lies in (last_cycled_tick, tick], so a robot
// that skipped the frame of its send tick still reports at its next cycle.
bool should_send(int64_t last_cycled_tick, int64_t tick, int player, int send_every_ticks);

// The content checks of accept() that do not depend on the owner or on what
// is held: player number, finite fields, ranges, enum values, tick >= 0.
// `field`, when given, is set to the name of the offending field.
Refusal check_report(const TeamReport& r, const MailboxPolicy& policy, const char** field = nullptr);

class TeamMailbox {
 public:
  TeamMailbox(RobotId owner, MailboxPolicy policy);

  // Files the report, or returns false and sets *why (when given) and
  // *field (the offending field of a content refusal).
  bool accept(const TeamReport& r, Refusal* why = nullptr, const char** field = nullptr);

  std::vector<TeamReport> deliver(int64_t tick) const;

  // Players (1..3) of teammates that are active (by player - 1), not
  // silent, and whose latest report due before `tick` is not held.
  std::vector<int> missing(int64_t tick, const std::array<bool, kPlayersPerTeam>& active) const;

  void mark_silent(int player);
  bool silent(int player) const;

  RobotId owner() const { return owner_; }
  const MailboxPolicy& policy() const { return policy_; }

 private:
  // Enough for the reports a teammate can be ahead by plus the one due.
  static constexpr size_t kHeldPerTeammate = 4;

  RobotId owner_;
  MailboxPolicy policy_;
  std::array<std::deque<TeamReport>, kPlayersPerTeam> held_;  // per player - 1, oldest first
  std::array<int64_t, kPlayersPerTeam> heard_tick_{{-1, -1, -1}};  // newest tick come, accepted or not
  std::array<bool, kPlayersPerTeam> silent_{};
};

}  // namespace legged::teamcomm
