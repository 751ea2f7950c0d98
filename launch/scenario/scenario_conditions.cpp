#include "launch/scenario/scenario_conditions.h"

#include <cmath>
#include <sstream>

namespace legged::launch::scenario {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << v;
  return s.str();
}
std::string point(const Vec2& p) { return "(" + num(p.x) + ", " + num(p.y) + ")"; }
std::string box(const Span& x, const Span& y) {
  return "x in [" + num(x.lo_m) + ", " + num(x.hi_m) + "], y in [" + num(y.lo_m) + ", " + num(y.hi_m) + "]";
}
bool inside(const Vec2& p, const Span& x, const Span& y) {
  return p.x >= x.lo_m && p.x <= x.hi_m && p.y >= y.lo_m && p.y <= y.hi_m;
}
const char* goal_name(std::optional<GoalColour> g) {
  return !g ? "none" : *g == GoalColour::kYellow ? "yellow" : "blue";
}
std::string yes(bool b) { return b ? "true" : "false"; }

}  // namespace

bool event_matches(const EventMatcher& m, const SeenEvent& e) {
  if (e.type != m.type) return false;
  if (!m.command_id.empty() && e.command_id != m.command_id) return false;
  if (!m.detail_contains.empty() && e.detail.find(m.detail_contains) == std::string::npos) return false;
  if (m.robot) {
    bool found = false;
    for (int r : e.robots) found = found || r == m.robot->wire();
    if (!found) return false;
  }
  if (m.team) {
    // The referee names a team's decisions by colour first ("red (unsw) scores"),
    // and a robot's by its wire id.
    const std::string colour = team_colour_name(*m.team);
    bool found = e.detail.rfind(colour + " ", 0) == 0;
    for (int r : e.robots) found = found || (r / kPlayersPerTeam) == static_cast<int>(*m.team);
    if (!found) return false;
  }
  return true;
}

std::string describe(const EventMatcher& m) {
  std::string s = std::string("event ") + referee_event_type_name(m.type);
  if (m.team) s += std::string(" team ") + team_colour_name(*m.team);
  if (m.robot) s += " robot " + m.robot->name();
  if (!m.detail_contains.empty()) s += " detail containing \"" + m.detail_contains + "\"";
  if (!m.command_id.empty()) s += " id " + m.command_id;
  return s;
}

Verdict evaluate(const Condition& c, const Snapshot& s, int64_t after_tick) {
  Verdict v;
  const GameState& g = s.game;
  switch (c.kind) {
    case ConditionKind::kScore:
      v.expected = "score " + std::to_string(c.score[0]) + "-" + std::to_string(c.score[1]);
      v.seen = "score " + std::to_string(g.teams[0].score) + "-" + std::to_string(g.teams[1].score);
      v.ok = g.teams[0].score == c.score[0] && g.teams[1].score == c.score[1];
      break;
    case ConditionKind::kState:
      v.expected = std::string("state ") + play_state_name(c.state);
      v.seen = std::string("state ") + play_state_name(g.state);
      v.ok = g.state == c.state;
      break;
    case ConditionKind::kHalf:
      v.expected = "half " + std::to_string(c.half);
      v.seen = "half " + std::to_string(g.half);
      v.ok = g.half == c.half;
      break;
    case ConditionKind::kPaused:
      v.expected = "paused " + yes(c.flag);
      v.seen = "paused " + yes(g.paused);
      v.ok = g.paused == c.flag;
      break;
    case ConditionKind::kKickoff:
      v.expected = std::string("kick-off ") + team_colour_name(c.team);
      v.seen = std::string("kick-off ") + team_colour_name(g.kickoff_team);
      v.ok = g.kickoff_team == c.team;
      break;
    case ConditionKind::kAttacksYellow: {
      v.expected = std::string(team_colour_name(c.team)) + " attacks yellow";
      const bool a = g.team(c.team).attacks_yellow;
      v.seen = std::string(team_colour_name(c.team)) + (a ? " attacks yellow" : " attacks blue");
      v.ok = a;
      break;
    }
    case ConditionKind::kPenalized: {
      const bool p = g.team(c.robot.team).penalized[c.robot.player - 1];
      v.expected = c.robot.name() + (c.flag ? " penalized" : " not penalized");
      v.seen = c.robot.name() + (p ? " penalized" : " not penalized");
      v.ok = p == c.flag;
      break;
    }
    case ConditionKind::kBallIn:
      v.expected = "ball in " + box(c.x, c.y);
      v.seen = "ball at " + point(s.ball_m);
      v.ok = inside(s.ball_m, c.x, c.y);
      break;
    case ConditionKind::kBallInGoal:
      v.expected = std::string("ball in goal ") + goal_name(c.goal);
      v.seen = std::string("ball in goal ") + goal_name(s.ball_in_goal);
      v.ok = s.ball_in_goal == c.goal;
      break;
    case ConditionKind::kRobotIn: {
      const Vec2 p = s.robots[c.robot.wire()].position();
      v.expected = c.robot.name() + " in " + box(c.x, c.y);
      v.seen = c.robot.name() + " at " + point(p);
      v.ok = inside(p, c.x, c.y);
      break;
    }
    case ConditionKind::kRobotAt: {
      const Vec2 p = s.robots[c.robot.wire()].position();
      const double d = (p - Vec2{c.x_m, c.y_m}).norm();
      v.expected = c.robot.name() + " within " + num(c.within_m) + " m of " + point({c.x_m, c.y_m});
      v.seen = c.robot.name() + " at " + point(p) + ", " + num(d) + " m away";
      v.ok = d <= c.within_m;
      break;
    }
    case ConditionKind::kDistance: {
      const Vec2 a = s.robots[c.robot.wire()].position();
      const Vec2 b = c.other ? s.robots[c.other->wire()].position() : s.ball_m;
      const double d = (a - b).norm();
      const std::string pair = c.robot.name() + " to " + (c.other ? c.other->name() : std::string("ball"));
      v.expected = "distance " + pair;
      if (c.below_m) v.expected += " below " + num(*c.below_m) + " m";
      if (c.above_m) v.expected += std::string(c.below_m ? " and" : "") + " above " + num(*c.above_m) + " m";
      v.seen = "distance " + num(d) + " m";
      v.ok = (!c.below_m || d < *c.below_m) && (!c.above_m || d > *c.above_m);
      break;
    }
    case ConditionKind::kPoseError: {
      v.expected = c.robot.name() + " pose error below " + num(*c.below_m) + " m";
      const std::optional<Pose2D> b = s.belief ? s.belief(c.robot) : std::nullopt;
      if (!b) {
        v.seen = "no RobotStatus from " + c.robot.name() + " for this tick";
        break;
      }
      const double e = (b->position() - s.robots[c.robot.wire()].position()).norm();
      v.seen = "belief " + point(b->position()) + ", truth " + point(s.robots[c.robot.wire()].position()) +
               ": error " + num(e) + " m";
      v.ok = e < *c.below_m;
      break;
    }
    case ConditionKind::kEvent:
    case ConditionKind::kNoEvent: {
      const bool want = c.kind == ConditionKind::kEvent;
      v.expected = (want ? "" : "no ") + describe(c.event) + (c.since_start ? " since the start" : " since the step began");
      const SeenEvent* hit = nullptr;
      for (const SeenEvent& e : *s.events) {
        if ((c.since_start || e.tick > after_tick) && e.tick <= s.tick && event_matches(c.event, e)) {
          hit = &e;
          break;
        }
      }
      v.seen = hit ? std::string("event ") + referee_event_type_name(hit->type) + " at tick " + std::to_string(hit->tick) + ": " + hit->detail : "no such event";
      v.ok = want == (hit != nullptr);
      break;
    }
    case ConditionKind::kClock: {
      v.expected = "clock";
      if (c.below_m) v.expected += " below " + num(*c.below_m) + " s";
      if (c.above_m) v.expected += std::string(c.below_m ? " and" : "") + " above " + num(*c.above_m) + " s";
      v.seen = "clock " + num(g.half_remaining_s) + " s";
      v.ok = (!c.below_m || g.half_remaining_s < *c.below_m) && (!c.above_m || g.half_remaining_s > *c.above_m);
      break;
    }
    case ConditionKind::kAnswer: {
      v.expected = "command " + c.event.command_id + (c.flag ? " applied" : " rejected");
      if (!c.event.detail_contains.empty()) v.expected += " with \"" + c.event.detail_contains + "\"";
      const SeenEvent* hit = nullptr;
      for (const SeenEvent& e : *s.events) {
        const bool answer = e.type == RefereeEventType::kApplied || e.type == RefereeEventType::kRejected;
        if (e.command_id == c.event.command_id && e.tick <= s.tick && answer) {
          hit = &e;
        }
      }
      if (!hit) {
        v.seen = "no answer to " + c.event.command_id + " yet";
        break;
      }
      v.seen = std::string(referee_event_type_name(hit->type)) + " at tick " + std::to_string(hit->tick) + ": " + hit->detail;
      v.ok = hit->accepted == c.flag &&
             (c.event.detail_contains.empty() || hit->detail.find(c.event.detail_contains) != std::string::npos);
      break;
    }
  }
  return v;
}

}  // namespace legged::launch::scenario
