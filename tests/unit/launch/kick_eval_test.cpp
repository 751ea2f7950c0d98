// The kick evaluation (launch/eval/kick_eval.h) over the world's two kick
// models: the triggered kick follows its success probability (none at 0,
// nearly every kick at 1), the legs' contact has none (the probability
// changes nothing), and the same setup gives the same kicks.
#include "launch/eval/kick_eval.h"

#include <gtest/gtest.h>

#include "common/config/config_paths.h"

namespace legged::eval {
namespace {

KickEvalSetup setup_of(worldsim::KickModel model) {
  KickEvalSetup s;
  s.field = *FieldModel::load(config_dir() + "/field.yaml");
  s.robot = *RobotModel::load(config_dir() + "/robot.yaml");
  s.team = *TeamConfig::load(config_dir() + "/teams/unsw.yaml");
  s.physics.kick_model = model;
  s.kicks = 12;
  return s;
}

TEST(KickEval, TheTriggeredKickFollowsItsProbability) {
  KickEvalSetup s = setup_of(worldsim::KickModel::kTriggered);
  s.physics.kick_success_probability = 0.0;
  const KickOffsetResult never = run_kicks(s, 0.0, 0);
  ASSERT_EQ(never.error, "");
  EXPECT_EQ(never.successes, 0);
  s.physics.kick_success_probability = 1.0;
  const KickOffsetResult always = run_kicks(s, 0.0, 0);
  // Every kick is struck; its direction spread (0.12 rad) may still take
  // one beyond 15 degrees.
  EXPECT_GE(always.successes, s.kicks - 2);
  EXPECT_GT(always.mean_distance_m, never.mean_distance_m + 0.8);
}

TEST(KickEval, TheLegsKickHasNoSuccessProbabilityAndTheSameSetupGivesTheSameKicks) {
  KickEvalSetup s = setup_of(worldsim::KickModel::kLegContact);
  s.physics.kick_success_probability = 0.0;
  const KickOffsetResult a = run_kicks(s, 0.0, 0), b = run_kicks(s, 0.0, 0);
  s.physics.kick_success_probability = 1.0;
  const KickOffsetResult c = run_kicks(s, 0.0, 0);
  ASSERT_EQ(a.error, "");
  ASSERT_EQ(a.kicks.size(), b.kicks.size());
  ASSERT_EQ(a.kicks.size(), c.kicks.size());
  for (size_t i = 0; i < a.kicks.size(); ++i) {
    EXPECT_EQ(a.kicks[i].distance_m, b.kicks[i].distance_m);
    EXPECT_EQ(a.kicks[i].distance_m, c.kicks[i].distance_m) << "kick " << i << " depends on the probability";
  }
  // Another offset index is another set of seeds.
  const KickOffsetResult d = run_kicks(s, 0.0, 1);
  bool differs = false;
  for (size_t i = 0; i < a.kicks.size(); ++i) differs = differs || a.kicks[i].distance_m != d.kicks[i].distance_m;
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace legged::eval
