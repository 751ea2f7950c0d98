// The penalty kick simulator of `legged tournament` (shootout_kick.h).
#include "referee/app/tournament/shootout_kick.h"

#include <gtest/gtest.h>

#include <set>

#include "common/config/config_paths.h"
#include "tests/unit/robot/committed_robot_distance.h"

namespace legged::referee {
namespace {

KickSetup setup_for(const std::string& striker, const std::optional<std::string>& goalie, uint64_t seed) {
  const std::string dir = config_dir();
  KickSetup s;
  s.field = *FieldModel::load(dir + "/field.yaml");
  s.robot = *RobotModel::load(dir + "/robot.yaml");
  s.robot_distance = robot::testing::committed_robot_distance();
  s.striker = *TeamConfig::load(*team_config_path(dir, striker));
  if (goalie) s.goalie = *TeamConfig::load(*team_config_path(dir, *goalie));
  s.seed = seed;
  return s;
}

TEST(ShootoutKick, SameSeedSameKick) {
  const KickSetup s = setup_for("unsw", "cmu", 42);
  const KickOutcome a = simulate_kick(s);
  const KickOutcome b = simulate_kick(s);
  EXPECT_EQ(a.goal, b.goal);
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.ball_end_m.x, b.ball_end_m.x);
  EXPECT_EQ(a.ball_end_m.y, b.ball_end_m.y);
}

TEST(ShootoutKick, DifferentSeedsDifferentKicks) {
  const KickOutcome a = simulate_kick(setup_for("unsw", "cmu", 1));
  const KickOutcome b = simulate_kick(setup_for("unsw", "cmu", 2));
  EXPECT_TRUE(a.ticks != b.ticks || a.ball_end_m.x != b.ball_end_m.x || a.ball_end_m.y != b.ball_end_m.y);
}

TEST(ShootoutKick, StrikerWithNoGoalieScoresMostKicks) {
  int goals = 0;
  const int kicks = 10;
  for (int k = 1; k <= kicks; ++k) {
    const KickOutcome o = simulate_kick(setup_for("unsw", std::nullopt, kick_seed(7, 0, k)));
    if (o.goal) ++goals;
  }
  EXPECT_GE(goals, 6) << goals << " of " << kicks;
}

TEST(ShootoutKick, AGoalieSavesSomeKicks) {
  int with_goalie = 0, without = 0;
  for (int k = 1; k <= 10; ++k) {
    with_goalie += simulate_kick(setup_for("unsw", "cmu", kick_seed(7, 0, k))).goal ? 1 : 0;
    without += simulate_kick(setup_for("unsw", std::nullopt, kick_seed(7, 0, k))).goal ? 1 : 0;
  }
  EXPECT_LT(with_goalie, without);
  EXPECT_GT(with_goalie, 0);
}

TEST(ShootoutKick, AGoalieThatPlaysItsRoleSavesMoreThanOneHeldOnItsLine) {
  int playing = 0, held = 0;
  for (int k = 1; k <= 10; ++k) {
    KickSetup s = setup_for("unsw", "unsw", kick_seed(7, 0, k));
    playing += simulate_kick(s).goal ? 1 : 0;
    s.goalie_plays = false;
    held += simulate_kick(s).goal ? 1 : 0;
  }
  EXPECT_LT(playing, held) << playing << " goals against a playing goalie, " << held << " against a held one";
}

TEST(ShootoutKick, KickSeedsDifferBySideAndNumber) {
  std::set<uint64_t> seen;
  for (int side = 0; side < 2; ++side) {
    for (int k = 1; k <= 60; ++k) seen.insert(kick_seed(5, side, k));
  }
  EXPECT_EQ(seen.size(), 120u);
  EXPECT_NE(kick_seed(5, 0, 1), kick_seed(5, 1, 1));
  EXPECT_NE(kick_seed(5, 0, 1), kick_seed(5, 0, 2));
  EXPECT_NE(kick_seed(5, 0, 1), kick_seed(6, 0, 1));
}

TEST(ShootoutKick, ShootoutIsDeterministicAndValid) {
  const KickSetup k = setup_for("unsw", "cmu", 1);
  const ShootoutSetup s{k.field, k.robot, k.robot_distance, k.striker, *k.goalie, 99, kKickDurationS, 50};
  auto a = simulate_shootout(s);
  auto b = simulate_shootout(s);
  ASSERT_TRUE(a) << a.status().message();
  ASSERT_TRUE(b);
  EXPECT_EQ(*a, *b);
  EXPECT_TRUE(referee::tournament::validate_shootout(*a, 50).ok());
  EXPECT_NE(a->home_goals(), a->away_goals());
}

}  // namespace
}  // namespace legged::referee
