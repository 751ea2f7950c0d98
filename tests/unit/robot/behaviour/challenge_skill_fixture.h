// The fixture of the challenge-skill tests: the SkillInputs of one
// hand-built world (behaviour_test_world.h) for the ChallengeParams a test
// suite chooses, with the line-up point and the defensive position given
// in the team frame.
#pragma once

#include <gtest/gtest.h>

#include <optional>

#include "behaviour_test_world.h"
#include "robot/behaviour/challenge/challenge_params.h"
#include "robot/behaviour/challenge/challenge_skills.h"

namespace legged::robot::testing {

class ChallengeSkillFixture : public ::testing::Test {
 protected:
  explicit ChallengeSkillFixture(const challenge::ChallengeParams& params) : params_(params) {}

  // line_up_team none: line the ball up with the aim (the target goal).
  challenge::SkillInputs inputs_for(const WorldState& w, const std::optional<Vec2>& line_up_team, const Vec2& defence_team) {
    world_ = w;
    challenge::SkillInputs in;
    in.world = &world_;
    in.aim_m = world_.target_goal.relative_m;
    // value_or: a whole Vec2 either way (GCC's maybe-uninitialized misreads
    // a dereference of the optional under the sanitizers' inlining).
    const Vec2 line_up = line_up_team.value_or(Vec2{});
    in.line_up_m = line_up_team.has_value() ? world_.pose_team.to_relative(line_up) : in.aim_m;
    in.defence_m = world_.pose_team.to_relative(defence_team);
    in.ctx = &ctx_;
    in.params = &params_;
    in.field = &field_;
    return in;
  }

  FieldModel field_;
  skills::SkillContext ctx_ = test_context();
  challenge::ChallengeParams params_;
  WorldState world_;
};

}  // namespace legged::robot::testing
