#include "teamcomm/team_mailbox.h"

#include <cmath>
#include <utility>

namespace legged::teamcomm {

namespace {

bool finite(double v) { return std::isfinite(v); }

bool in_range(double v, double lo, double hi) { return v >= lo && v <= hi; }

constexpr double kMaxConfidence = 1000.0;
// Headings are kept in (-pi, pi]; anything beyond a full turn is nonsense.
constexpr double kMaxAbsHeadingRad = 2.0 * kPi;

}  // namespace

const char* refusal_name(Refusal r) {
  switch (r) {
    case Refusal::kNone: return "accepted";
    case Refusal::kOtherTeam: return "from the other team";
    case Refusal::kFromSelf: return "from this robot itself";
    case Refusal::kBadPlayer: return "player number not 1..3";
    case Refusal::kNotFinite: return "a field is NaN or infinite";
    case Refusal::kOutOfRange: return "a field is out of range";
    case Refusal::kNotNewer: return "not newer than the report held";
  }
  return "unknown";
}

MailboxPolicy MailboxPolicy::from(const TeamcommDef& def, const FieldModel& field, double margin_m) {
  MailboxPolicy p;
  p.send_every_ticks = def.send_every_ticks;
  p.stale_after_ticks = def.stale_after_ticks;
  p.max_abs_x_m = field.half_length_m() + margin_m;
  p.max_abs_y_m = field.half_width_m() + margin_m;
  return p;
}

bool is_send_tick(int64_t tick, int player, int send_every_ticks) {
  return tick >= 0 && send_every_ticks > 0 && (tick + player) % send_every_ticks == 0;
}

int64_t last_send_tick_before(int64_t tick, int player, int send_every_ticks) {
  if (send_every_ticks <= 0 || tick <= 0) return -1;
  const int64_t n = send_every_ticks;
  // The largest s <= tick - 1 with (s + player) % n == 0.
  const int64_t top = tick - 1;
  const int64_t s = top - ((top + player) % n + n) % n;
  return s >= 0 ? s : -1;
}

bool should_send(int64_t last_cycled_tick, int64_t tick, int player, int send_every_ticks) {
  return last_send_tick_before(tick + 1, player, send_every_ticks) > last_cycled_tick;
}

Refusal check_report(const TeamReport& r, const MailboxPolicy& policy, const char** field) {
  auto fault = [&](Refusal why, const char* name) {
    if (field) *field = name;
    return why;
  };
  if (r.sender.player < 1 || r.sender.player > kPlayersPerTeam) return fault(Refusal::kBadPlayer, "robot_id");
  const std::pair<const char*, double> values[] = {
      {"pose.x_m", r.pose.x_m},         {"pose.y_m", r.pose.y_m},     {"pose.heading_rad", r.pose.heading_rad},
      {"pose_confidence", r.pose_confidence}, {"ball_x_m", r.ball_m.x}, {"ball_y_m", r.ball_m.y},
      {"ball_confidence", r.ball_confidence}, {"ball_age_s", r.ball_age_s}};
  for (const auto& [name, v] : values) {
    if (!finite(v)) return fault(Refusal::kNotFinite, name);
  }
  if (r.tick < 0) return fault(Refusal::kOutOfRange, "tick");
  if (std::fabs(r.pose.x_m) > policy.max_abs_x_m) return fault(Refusal::kOutOfRange, "pose.x_m");
  if (std::fabs(r.pose.y_m) > policy.max_abs_y_m) return fault(Refusal::kOutOfRange, "pose.y_m");
  if (std::fabs(r.pose.heading_rad) > kMaxAbsHeadingRad) return fault(Refusal::kOutOfRange, "pose.heading_rad");
  if (r.ball_known && std::fabs(r.ball_m.x) > policy.max_abs_x_m) return fault(Refusal::kOutOfRange, "ball_x_m");
  if (r.ball_known && std::fabs(r.ball_m.y) > policy.max_abs_y_m) return fault(Refusal::kOutOfRange, "ball_y_m");
  if (!in_range(r.pose_confidence, 0.0, kMaxConfidence)) return fault(Refusal::kOutOfRange, "pose_confidence");
  if (!in_range(r.ball_confidence, 0.0, kMaxConfidence)) return fault(Refusal::kOutOfRange, "ball_confidence");
  if (r.ball_age_s < 0.0) return fault(Refusal::kOutOfRange, "ball_age_s");
  if (static_cast<int>(r.role) > static_cast<int>(Role::kGoalie)) return fault(Refusal::kOutOfRange, "role");
  if (static_cast<int>(r.intention) > static_cast<int>(Intention::kSupporting)) {
    return fault(Refusal::kOutOfRange, "intention");
  }
  return Refusal::kNone;
}

TeamMailbox::TeamMailbox(RobotId owner, MailboxPolicy policy) : owner_(owner), policy_(policy) {}

bool TeamMailbox::accept(const TeamReport& r, Refusal* why, const char** field) {
  Refusal cause = Refusal::kNone;
  if (r.sender.team != owner_.team) {
    cause = Refusal::kOtherTeam;
  } else if (r.sender.player == owner_.player) {
    cause = Refusal::kFromSelf;
  } else {
    cause = check_report(r, policy_, field);
  }
  const bool teammate = cause == Refusal::kNone || cause == Refusal::kNotFinite || cause == Refusal::kOutOfRange;
  const size_t k = static_cast<size_t>(r.sender.player - 1);
  if (teammate) {
    // Come, even when malformed: not waited for any more (see missing()).
    if (r.tick > heard_tick_[k]) heard_tick_[k] = r.tick;
    silent_[k] = false;
  }
  if (cause == Refusal::kNone && !held_[k].empty() && r.tick <= held_[k].back().tick) cause = Refusal::kNotNewer;
  if (why) *why = cause;
  if (cause != Refusal::kNone) return false;
  held_[k].push_back(r);
  while (held_[k].size() > kHeldPerTeammate) held_[k].pop_front();
  return true;
}

std::vector<TeamReport> TeamMailbox::deliver(int64_t tick) const {
  std::vector<TeamReport> out;
  for (const auto& held : held_) {
    for (auto it = held.rbegin(); it != held.rend(); ++it) {
      if (it->tick >= tick) continue;
      if (tick - it->tick <= policy_.stale_after_ticks) out.push_back(*it);
      break;
    }
  }
  return out;
}

std::vector<int> TeamMailbox::missing(int64_t tick, const std::array<bool, kPlayersPerTeam>& active) const {
  std::vector<int> out;
  for (int player = 1; player <= kPlayersPerTeam; ++player) {
    const size_t k = static_cast<size_t>(player - 1);
    if (player == owner_.player || !active[k] || silent_[k]) continue;
    const int64_t due = last_send_tick_before(tick, player, policy_.send_every_ticks);
    if (due < 0) continue;
    if (heard_tick_[k] >= due) continue;
    out.push_back(player);
  }
  return out;
}

void TeamMailbox::mark_silent(int player) {
  if (player >= 1 && player <= kPlayersPerTeam) silent_[static_cast<size_t>(player - 1)] = true;
}

bool TeamMailbox::silent(int player) const {
  return player >= 1 && player <= kPlayersPerTeam && silent_[static_cast<size_t>(player - 1)];
}

}  // namespace legged::teamcomm
