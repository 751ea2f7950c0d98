// Hand-built world states for the behaviour tests: a robot attacking the
// yellow goal, so the team frame is the field frame.
#pragma once

#include "common/config/robot_model.h"
#include "robot/core/team_config.h"
#include "common/field/field_model.h"
#include "robot/behaviour/seed_behaviour.h"
#include "robot/localisation/world_model.h"

namespace legged::robot::testing {

inline WorldState world_at(const Pose2D& pose, const Vec2& ball, bool ball_seen = true) {
  const FieldModel field;
  WorldState w;
  w.tick = 100;
  w.pose = w.pose_team = pose;
  w.pose_confidence = 900;
  w.attacks_yellow = true;
  w.ball.known = true;
  w.ball.seen_now = ball_seen;
  w.ball.age_s = ball_seen ? 0.0 : 0.2;
  w.ball.field_m = w.ball_team_m = ball;
  w.ball.relative_m = pose.to_relative(ball);
  w.ball.confidence = 800;
  w.target_goal.relative_m = pose.to_relative({field.half_length_m(), 0.0});
  w.own_goal.relative_m = pose.to_relative({-field.half_length_m(), 0.0});
  return w;
}

inline WorldState world_without_ball(const Pose2D& pose) {
  WorldState w = world_at(pose, {0.0, 0.0});
  w.ball = BallBelief{};
  return w;
}

inline TeamConfig seed_team() {
  TeamConfig t;
  t.name = "test";
  t.behaviour.kind = BehaviourKind::kSeed;
  return t;
}

inline skills::SkillContext test_context() {
  return make_skill_context(seed_team().walk, seed_team().behaviour, RobotModel{}, FieldModel{});
}

inline RobotInputs playing_inputs(int64_t tick = 100) {
  RobotInputs in;
  in.tick = tick;
  in.game.state = PlayState::kPlaying;
  in.game.team(TeamColour::kRed).attacks_yellow = true;
  return in;
}

}  // namespace legged::robot::testing
