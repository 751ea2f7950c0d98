#include "launch/eval/challenge_setup.h"

#include <algorithm>
#include <cmath>

#include "common/core/rng.h"
#include "common/core/robot_id.h"

namespace legged::launch::eval {
namespace {

constexpr uint64_t kSetupStream = 7000;  // RngStream(seed, kSetupStream): the referee's draw
constexpr int kMaxTries = 1000;
constexpr double kWallMarginM = 0.25;  // body centres this far inside the border

// Red wire ids: player 1, 2, 3 are wires 0, 1, 2; blue player 1 is wire 3.
constexpr int kRed1 = 0, kRed2 = 1, kRed3 = 2, kBlue1 = 3;

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.dot(ab);
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + ab * t)).norm();
}

ChallengeLayout striker(const FieldModel& f, RngStream& rng, double ball_min_x_m) {
  const Vec2 goal = f.goal_centre_m(GoalColour::kYellow);
  const double hl = f.half_length_m(), hw = f.half_width_m();
  for (int i = 0; i < kMaxTries; ++i) {
    const Vec2 ball{rng.uniform(ball_min_x_m, hl - 0.45), rng.uniform(-hw + kWallMarginM, hw - kWallMarginM)};
    const Vec2 robot{rng.uniform(-hl + kWallMarginM, -0.1), rng.uniform(-hw + kWallMarginM, hw - kWallMarginM)};
    const double heading = rng.uniform(-kFacingSpreadRad, kFacingSpreadRad);
    if (!ball_between(robot, ball, goal)) continue;
    ChallengeLayout l;
    l.players.push_back({kRed2, {robot.x, robot.y, heading}});
    l.ball_m = ball;
    return l;
  }
  ChallengeLayout l;
  l.players.push_back({kRed2, {-hl / 2.0, 0.0, 0.0}});
  l.ball_m = {std::max(ball_min_x_m, hl / 2.0), 0.0};
  return l;
}

ChallengeLayout collaboration(const FieldModel& f, RngStream& rng) {
  const double hl = f.half_length_m(), hw = f.half_width_m();
  for (int i = 0; i < kMaxTries; ++i) {
    const Vec2 passer{rng.uniform(-hl + kWallMarginM, -hl / 2.0), rng.uniform(-hw + kWallMarginM, hw - kWallMarginM)};
    const Vec2 shooter{rng.uniform(0.3, hl - 0.5), rng.uniform(-hw + kWallMarginM, hw - kWallMarginM)};
    const Vec2 ball{rng.uniform(-hl + kWallMarginM, -0.2), rng.uniform(-hw + kWallMarginM, hw - kWallMarginM)};
    const double passer_heading = rng.uniform(-kFacingSpreadRad, kFacingSpreadRad);
    const double shooter_heading = rng.uniform(-kPi / 2.0, kPi / 2.0);
    if ((ball - passer).norm() >= (ball - shooter).norm()) continue;
    if ((ball - passer).norm() < 0.25) continue;  // not under the passer's body
    ChallengeLayout l;
    l.players.push_back({kRed2, {passer.x, passer.y, passer_heading}});
    l.players.push_back({kRed3, {shooter.x, shooter.y, shooter_heading}});
    l.ball_m = ball;
    return l;
  }
  ChallengeLayout l;
  l.players.push_back({kRed2, {-hl + 0.5, 0.0, 0.0}});
  l.players.push_back({kRed3, {hl / 2.0, 0.0, 0.0}});
  l.ball_m = {-hl / 2.0, 0.3};
  return l;
}

ChallengeLayout obstacles(const FieldModel& f, RngStream& rng) {
  // "placed on the field between the striker and the ball" (seed 9.1): the
  // ball beyond the penalty line.
  const double penalty_x = f.half_length_m() - f.def().penalty_depth_m;
  ChallengeLayout l = striker(f, rng, penalty_x + 0.1);
  const double hw = f.half_width_m();
  l.obstacles.push_back({kRed1, {0.0, rng.uniform(-hw + 0.4, hw - 0.4), kPi}});
  l.obstacles.push_back({kBlue1, {penalty_x, rng.uniform(-hw + 0.4, hw - 0.4), kPi}});
  return l;
}

}  // namespace

const char* challenge_kind_name(ChallengeKind k) {
  switch (k) {
    case ChallengeKind::kStriker:
      return "striker";
    case ChallengeKind::kCollaboration:
      return "collaboration";
    case ChallengeKind::kObstacles:
      return "obstacles";
  }
  return "striker";
}

bool parse_challenge_kind(const std::string& text, ChallengeKind* out) {
  for (ChallengeKind k : {ChallengeKind::kStriker, ChallengeKind::kCollaboration, ChallengeKind::kObstacles}) {
    if (text == challenge_kind_name(k)) {
      *out = k;
      return true;
    }
  }
  return false;
}

bool ball_between(const Vec2& robot_m, const Vec2& ball_m, const Vec2& goal_m) {
  return robot_m.x < ball_m.x && segment_distance(ball_m, robot_m, goal_m) <= kBetweenM;
}

ChallengeLayout draw_challenge_setup(ChallengeKind kind, const FieldModel& field, uint64_t seed) {
  RngStream rng(seed, kSetupStream);
  switch (kind) {
    case ChallengeKind::kStriker:
      return striker(field, rng, 0.15);
    case ChallengeKind::kCollaboration:
      return collaboration(field, rng);
    case ChallengeKind::kObstacles:
      return obstacles(field, rng);
  }
  return striker(field, rng, 0.15);
}

}  // namespace legged::launch::eval
