#include "launch/eval/challenge_eval.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "common/core/rng.h"
#include "engine/session.h"
#include "launch/sim/brain_world_bridge.h"
#include "robot/behaviour/challenge/challenge_behaviour.h"
#include "worldsim/physics/world.h"

namespace legged::launch::eval {
namespace {

robot::challenge::ChallengeParams params_for(ChallengeKind kind, size_t player_index, const FieldModel& field,
                                             bool avoid_obstacles) {
  if (kind == ChallengeKind::kObstacles && avoid_obstacles) return robot::challenge::obstacle_striker_params(field);
  if (kind != ChallengeKind::kCollaboration) return robot::challenge::striker_params(field);
  return player_index == 0 ? robot::challenge::passer_params(field) : robot::challenge::shooter_params(field);
}

GameState playing_state(const TeamConfig& team, double limit_s) {
  GameState g;
  g.state = PlayState::kPlaying;
  g.half_remaining_s = limit_s;
  g.team(TeamColour::kRed).name = team.name;
  g.team(TeamColour::kRed).attacks_yellow = true;
  g.team(TeamColour::kBlue).name = "obstacles";
  g.team(TeamColour::kBlue).attacks_yellow = false;
  return g;
}

// Distance from a body's centre to its rectangle's edge along dir (unit).
double body_extent_along(const Pose2D& pose, const Vec2& dir, const BodyDef& body) {
  const Vec2 local = dir.rotated(-pose.heading_rad);
  const double hx = body.length_m / 2.0, hy = body.width_m / 2.0;
  const double tx = std::abs(local.x) > 1e-9 ? hx / std::abs(local.x) : 1e18;
  const double ty = std::abs(local.y) > 1e-9 ? hy / std::abs(local.y) : 1e18;
  return std::min(tx, ty);
}

}  // namespace

double body_gap_m(const Pose2D& a, const Pose2D& b, const BodyDef& body) {
  const Vec2 d = b.position() - a.position();
  const double dist = d.norm();
  if (dist < 1e-9) return -body.width_m;
  const Vec2 u = d * (1.0 / dist);
  return dist - body_extent_along(a, u, body) - body_extent_along(b, u * -1.0, body);
}

double ball_gap_m(const Pose2D& pose, const Vec2& ball_m, double ball_radius_m, const BodyDef& body) {
  const Vec2 local = (ball_m - pose.position()).rotated(-pose.heading_rad);
  const double hx = body.length_m / 2.0, hy = body.width_m / 2.0;
  const double ox = std::abs(local.x) - hx, oy = std::abs(local.y) - hy;
  const double to_rectangle = ox > 0.0 || oy > 0.0 ? std::hypot(std::max(ox, 0.0), std::max(oy, 0.0)) : std::max(ox, oy);
  return to_rectangle - ball_radius_m;
}

void PassWatch::observe(const Vec2& ball_m, const Pose2D& passer, const Pose2D& shooter) {
  if (ball_x_before_m_ <= 0.0 && ball_m.x > 0.0) crossed_ = true;
  if (ball_m.x <= 0.0) crossed_ = false;
  ball_x_before_m_ = ball_m.x;
  if (ball_gap_m(passer, ball_m, ball_radius_m_, body_) <= kContactGapM) passed_ = false;
  if (crossed_ && ball_gap_m(shooter, ball_m, ball_radius_m_, body_) <= kContactGapM) passed_ = true;
}

bool bodies_in_contact(const Pose2D& a, const Pose2D& b, const BodyDef& body) {
  return body_gap_m(a, b, body) <= kContactGapM;
}

double rules_time_limit_s(ChallengeKind kind) { return kind == ChallengeKind::kStriker ? 180.0 : 240.0; }

uint64_t trial_seed(uint64_t base, int index) {
  RngStream rng(base, 6000 + static_cast<uint64_t>(index));
  return rng.next_u64();
}

ChallengeOutcome run_challenge(const ChallengeSetup& setup, const ChallengeProgress& progress,
                               const ChallengeTrace& trace) {
  ChallengeOutcome out;
  out.layout = draw_challenge_setup(setup.kind, setup.field, setup.seed);
  TeamConfig team = setup.team;
  team.walk.motion = WalkMotion::kPWalk;

  engine::SessionDef def;
  def.world = sim::evaluation_world(setup.field, setup.robot, setup.seed);
  def.robot_distance = setup.robot_distance;
  for (size_t i = 0; i < out.layout.players.size(); ++i) {
    const RobotId id = *RobotId::from_wire(out.layout.players[i].wire_id);
    const robot::challenge::ChallengeParams params = params_for(setup.kind, i, setup.field, setup.avoid_obstacles);
    // Put down by hand at a random spot it is not told (the rules).
    def.robots.push_back({id, team, out.layout.players[i].pose,
                          [id, team, params, &setup]() -> std::unique_ptr<robot::Behaviour> {
                            return std::make_unique<robot::challenge::ChallengeBehaviour>(
                                id, team.walk, team.behaviour, setup.robot, setup.field, params);
                          },
                          true});
  }
  for (const PlacedRobot& r : out.layout.obstacles) def.standing.push_back({*RobotId::from_wire(r.wire_id), r.pose});
  def.ball_m = out.layout.ball_m;
  engine::Session session(std::move(def));
  const worldsim::World& world = session.world();

  const double limit_s = setup.time_limit_s > 0.0 ? setup.time_limit_s : rules_time_limit_s(setup.kind);
  const int64_t limit_ticks = static_cast<int64_t>(std::llround(limit_s / kTickS));
  const GameState playing = playing_state(team, limit_s);
  std::vector<bool> touching(out.layout.players.size() * out.layout.obstacles.size(), false);
  std::vector<std::string> last_skill(out.layout.players.size());
  const Vec2 target = setup.field.goal_centre_m(GoalColour::kYellow);

  std::vector<Pose2D> pose_at_tick(out.layout.players.size());
  // Collaboration: player 0 is the passer, player 1 the shooter.
  PassWatch pass(setup.field.def().ball_diameter_m / 2.0, setup.robot.body, world.ball().position_m);
  while (out.ticks < limit_ticks) {
    const int64_t tick = world.tick();
    // The truth the trace pairs with the tick's beliefs: before the step.
    const Vec2 ball_at_tick = world.ball().position_m;
    for (size_t i = 0; i < out.layout.players.size(); ++i) {
      pose_at_tick[i] = world.robot(out.layout.players[i].wire_id).pose;
    }
    const Status st = session.step([&](RobotId, int64_t t) {
      GameState g = playing;
      g.tick = t;
      g.half_remaining_s = limit_s - out.ticks * kTickS;
      return g;
    });
    if (!st.ok()) {
      std::fprintf(stderr, "error: challenge: %s\n", st.message().c_str());
      break;
    }
    for (size_t i = 0; i < out.layout.players.size(); ++i) {
      const int w = out.layout.players[i].wire_id;
      const robot::RobotOutputs& o = *session.outputs(w);
      ++out.skills[o.skill];
      last_skill[i] = o.skill;
      if (trace) trace({tick, w, pose_at_tick[i], ball_at_tick, o.belief, o.skill});
    }
    ++out.ticks;

    for (size_t i = 0; i < out.layout.players.size(); ++i) {
      const Pose2D p = world.robot(out.layout.players[i].wire_id).pose;
      if (setup.kind == ChallengeKind::kCollaboration && (i == 0 ? p.x_m > 0.0 : p.x_m < 0.0)) ++out.outside_half_ticks;
      for (size_t k = 0; k < out.layout.obstacles.size(); ++k) {
        const double gap = body_gap_m(p, world.robot(out.layout.obstacles[k].wire_id).pose, setup.robot.body);
        out.closest_gap_m = std::min(out.closest_gap_m, gap);
        const bool now = gap <= kContactGapM;
        const size_t slot = i * out.layout.obstacles.size() + k;
        if (now && !touching[slot]) {
          ++out.contacts;
          ++out.contact_skills[last_skill[i]];
        }
        touching[slot] = now;
      }
    }
    if (setup.kind == ChallengeKind::kCollaboration) {
      pass.observe(world.ball().position_m, world.robot(out.layout.players[0].wire_id).pose,
                   world.robot(out.layout.players[1].wire_id).pose);
      out.passed = pass.passed();
    }
    if (const auto goal = world.ball_in_goal()) {
      out.scored = *goal == GoalColour::kYellow;
      out.own_goal = !out.scored;
      break;
    }
    if (progress && out.ticks % kChallengeProgressTicks == 0) progress(out.ticks);
  }
  out.time_s = out.ticks * kTickS;
  out.ball_to_goal_m = out.scored ? 0.0 : (world.ball().position_m - target).norm();
  for (const PlacedRobot& r : out.layout.players) out.kicks += world.robot(r.wire_id).kicks;
  return out;
}

}  // namespace legged::launch::eval
