// The RoboCup 2000 challenges' setups (seed 9.1), drawn at random from a
// seed as the rules say the referee does: where the robots and the ball
// start. Field frame (DESIGN section 5); the challenge robots are red and
// attack the yellow goal (+x).
//
//   striker:       the ball in the front half, the striker in the back half
//                  and the ball between it and the goal: behind the ball in
//                  x and within kBetweenM of the line from the robot to the
//                  goal-mouth centre; the striker faces the goal's end
//                  (heading within +-kFacingSpreadRad of +x).
//   collaboration: the passer in the back half, the shooter in the front
//                  half (heading anywhere within +-90 degrees of +x), the
//                  ball in the back half nearer the passer.
//   obstacles:     the striker's setup with the ball beyond the penalty
//                  line, plus two stationary robots between striker and
//                  ball: one red on the halfway line and one blue on the
//                  penalty line (the front edge of the target goal's
//                  penalty area), at random widths, facing the striker's end.
// Which parts of the draw are ours: the seed says only "at random" and the
// constraints above; the ranges keep bodies inside the border.
//
// PROVIDES: draw_challenge_setup(kind, field, seed): deterministic for a
// seed; every draw satisfies the constraints (rejection with a bounded
// number of tries, then a fixed valid fallback).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/core/geometry.h"
#include "common/field/field_model.h"

namespace legged::launch::eval {

enum class ChallengeKind { kStriker, kCollaboration, kObstacles };
const char* challenge_kind_name(ChallengeKind k);
bool parse_challenge_kind(const std::string& text, ChallengeKind* out);

constexpr double kBetweenM = 0.35;
constexpr double kFacingSpreadRad = 0.785;  // 45 degrees

struct PlacedRobot {
  int wire_id = 1;
  Pose2D pose;
};

struct ChallengeLayout {
  std::vector<PlacedRobot> players;    // the robots the behaviour drives
  std::vector<PlacedRobot> obstacles;  // stationary robots (obstacles challenge)
  Vec2 ball_m;
};

ChallengeLayout draw_challenge_setup(ChallengeKind kind, const FieldModel& field, uint64_t seed);

// Whether the ball lies between a robot and the target goal (the striker
// rule above).
bool ball_between(const Vec2& robot_m, const Vec2& ball_m, const Vec2& goal_m);

}  // namespace legged::launch::eval
