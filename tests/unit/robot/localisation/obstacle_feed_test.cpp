// Recognised robots feed the seed's obstacle model (seed 9.2.4): the
// percepts adapter maps each to its obstacle, and the world model folds the
// sightings of every playing tick in with learning rate 1/sqrt(n).
#include <gtest/gtest.h>

#include <cmath>

#include "robot/localisation/localised_world_model.h"
#include "robot/localisation/percepts_adapter.h"

namespace legged::robot {
namespace {

RobotPercept robot_at(TeamColour team, Vec2 body_m) {
  RobotPercept r;
  r.team = team;
  r.object.seen = true;
  r.object.position_m = body_m;
  r.object.distance_m = 99.0;  // neck-relative: not what the adapter uses
  return r;
}

GameState playing() {
  GameState g;
  g.state = PlayState::kPlaying;
  g.team(TeamColour::kRed).attacks_yellow = true;
  g.team(TeamColour::kBlue).attacks_yellow = false;
  return g;
}

TEST(ObstacleFeed, EachRecognisedRobotIsASightingFromTheBodyCentre) {
  Percepts p;
  p.robots = {robot_at(TeamColour::kRed, {0.3, 0.4}), robot_at(TeamColour::kBlue, {0.5, -0.5})};
  const auto s = localisation::obstacles_from_percepts(p);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].id, localisation::ObstacleId::kRed);
  EXPECT_DOUBLE_EQ(s[0].distance_m, 0.5);
  EXPECT_DOUBLE_EQ(s[0].bearing_rad, std::atan2(0.4, 0.3));
  EXPECT_EQ(s[1].id, localisation::ObstacleId::kBlue);
  EXPECT_NEAR(s[1].bearing_rad, -kPi / 4, 1e-12);
  p.robots[0].object.seen = false;
  EXPECT_EQ(localisation::obstacles_from_percepts(p).size(), 1u);
}

TEST(ObstacleFeed, WorldModelBlendsSightingsWhilePlayingOnly) {
  const FieldModel field;
  LocalisationDef def;
  def.method = LocalisationMethod::kSeed;
  LocalisedWorldModel wm({TeamColour::kRed, 1}, field, def, 1);
  GameState set = playing();
  set.state = PlayState::kSet;
  Percepts seen;
  seen.robots = {robot_at(TeamColour::kBlue, {0.4, 0.0})};
  wm.update(seen, Odometry(), set, 0);  // placed: nothing observed
  EXPECT_FALSE(wm.state().obstacles[1].known);

  wm.update(seen, Odometry(), playing(), 1);
  const Pose2D pose = wm.state().pose;
  const Vec2 first = pose.to_parent({0.4, 0.0});
  ASSERT_TRUE(wm.state().obstacles[1].known);
  EXPECT_EQ(wm.state().obstacles[1].observations, 1);
  EXPECT_NEAR((wm.state().obstacles[1].field_m - first).norm(), 0.0, 1e-6);
  EXPECT_FALSE(wm.state().obstacles[0].known);

  // A second sighting 0.2 m farther moves it by 1/sqrt(2) of the gap.
  seen.robots = {robot_at(TeamColour::kBlue, {0.6, 0.0})};
  wm.update(seen, Odometry(), playing(), 2);
  const Vec2 second = wm.state().pose.to_parent({0.6, 0.0});
  const Vec2 expected = first * (1.0 - 1.0 / std::sqrt(2.0)) + second * (1.0 / std::sqrt(2.0));
  EXPECT_EQ(wm.state().obstacles[1].observations, 2);
  EXPECT_NEAR((wm.state().obstacles[1].field_m - expected).norm(), 0.0, 1e-6);
  EXPECT_NEAR((wm.state().obstacles[1].relative_m - wm.state().pose.to_relative(expected)).norm(), 0.0, 1e-6);
}

}  // namespace
}  // namespace legged::robot
