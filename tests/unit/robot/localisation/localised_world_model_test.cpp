// The localisation world model behind WorldModel, and the team config's
// `localisation:` section that chooses it.
#include "robot/core/team_config.h"
#include "robot/localisation/localised_world_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "common/field/kickoff.h"

namespace legged::robot {
namespace {

GameState game_in(PlayState state) {
  GameState g;
  g.state = state;
  g.team(TeamColour::kRed).attacks_yellow = true;
  g.team(TeamColour::kBlue).attacks_yellow = false;
  return g;
}

LocalisationDef def_of(LocalisationMethod m) {
  LocalisationDef d;
  d.method = m;
  return d;
}

Expected<TeamConfig> load_text(const std::string& text) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("loc_team_" + std::to_string(::getpid()) + ".yaml")).string();
  std::ofstream(path) << text;
  auto t = TeamConfig::load(path);
  std::filesystem::remove(path);
  return t;
}

TEST(LocalisationConfig, AbsentSectionMeansDeadReckoningAndTheSectionIsRead) {
  auto plain = load_text("display_name: X\n");
  ASSERT_TRUE(plain) << plain.status().message();
  EXPECT_EQ(plain->localisation.method, LocalisationMethod::kDeadReckoning);
  auto mcl = load_text("display_name: X\nlocalisation:\n  method: mcl\n  mcl_particles: 500\n");
  ASSERT_TRUE(mcl) << mcl.status().message();
  EXPECT_EQ(mcl->localisation.method, LocalisationMethod::kMcl);
  EXPECT_EQ(mcl->localisation.mcl_particles, 500);
  EXPECT_TRUE(mcl->localisation.seed_improvements);  // default
  auto report = load_text("display_name: X\nlocalisation:\n  method: seed\n  seed_improvements: false\n");
  ASSERT_TRUE(report) << report.status().message();
  EXPECT_FALSE(report->localisation.seed_improvements);
  auto bad = load_text("display_name: X\nlocalisation:\n  seed_improvements: maybe\n");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.status().message().find("localisation.seed_improvements"), std::string::npos) << bad.status().message();
}

TEST(LocalisationConfig, UnknownMethodMisspeltKeyAndBadParticleCountAreErrorsNamingTheKey) {
  auto bad = load_text("display_name: X\nlocalisation:\n  method: kalman\n");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.status().message().find("localisation.method"), std::string::npos) << bad.status().message();
  EXPECT_NE(bad.status().message().find("kalman"), std::string::npos);
  auto typo = load_text("display_name: X\nlocalisation:\n  methd: seed\n");
  ASSERT_FALSE(typo);
  EXPECT_NE(typo.status().message().find("localisation.methd"), std::string::npos) << typo.status().message();
  auto few = load_text("display_name: X\nlocalisation:\n  method: mcl\n  mcl_particles: 2\n");
  ASSERT_FALSE(few);
  EXPECT_NE(few.status().message().find("localisation.mcl_particles"), std::string::npos);
}

TEST(LocalisationConfig, ShippedTeamsChooseTheSeedMethodAndMcl) {
  auto unsw = TeamConfig::load(std::string(LEGGED_SOURCE_DIR) + "/configs/teams/unsw.yaml");
  auto cmu = TeamConfig::load(std::string(LEGGED_SOURCE_DIR) + "/configs/teams/cmu.yaml");
  ASSERT_TRUE(unsw && cmu);
  EXPECT_EQ(unsw->localisation.method, LocalisationMethod::kSeed);
  EXPECT_EQ(cmu->localisation.method, LocalisationMethod::kMcl);
}

TEST(LocalisedWorldModel, SetPlacesTheRobotAtKickOffInBothFramesForEitherMethod) {
  const FieldModel field;
  const RobotId id{TeamColour::kBlue, 3};
  for (LocalisationMethod m : {LocalisationMethod::kSeed, LocalisationMethod::kMcl}) {
    LocalisedWorldModel wm(id, field, def_of(m), 5);
    wm.update(Percepts(), Odometry{0.1, 0.0, 0.2}, game_in(PlayState::kSet), 0);
    const Pose2D expected = kickoff_pose(field, id, false, false);
    const WorldState& s = wm.state();
    EXPECT_NEAR(s.pose.x_m, expected.x_m, 0.05);
    EXPECT_NEAR(s.pose.y_m, expected.y_m, 0.05);
    EXPECT_NEAR(std::abs(normalize_angle_rad(s.pose.heading_rad - expected.heading_rad)), 0.0, 0.05);
    // Blue attacks the blue goal at -x: in its team frame it faces +x from its own (negative) half.
    EXPECT_LT(s.pose_team.x_m, 0.0);
    EXPECT_NEAR(std::abs(s.pose_team.heading_rad), 0.0, 0.05);
    EXPECT_GT(s.pose_confidence, 500.0);
  }
}

TEST(LocalisedWorldModel, StartUnplacedInPlayHasNoPoseInformationForEitherMethod) {
  const FieldModel field;
  const RobotId id{TeamColour::kRed, 2};
  for (LocalisationMethod m : {LocalisationMethod::kSeed, LocalisationMethod::kMcl}) {
    LocalisedWorldModel placed(id, field, def_of(m), 5);
    placed.update(Percepts(), Odometry{}, game_in(PlayState::kPlaying), 0);
    LocalisedWorldModel unplaced(id, field, def_of(m), 5);
    unplaced.start_unplaced();
    unplaced.update(Percepts(), Odometry{}, game_in(PlayState::kPlaying), 0);
    // Without start_unplaced the model assumes the kick-off spot and trusts it.
    EXPECT_GT(placed.state().pose_confidence, 500.0) << static_cast<int>(m);
    EXPECT_LT(unplaced.state().pose_confidence, 100.0) << static_cast<int>(m);
  }
}

TEST(LocalisedWorldModel, StartUnplacedStillTakesAKickOffPlacement) {
  const FieldModel field;
  const RobotId id{TeamColour::kRed, 2};
  LocalisedWorldModel wm(id, field, def_of(LocalisationMethod::kSeed), 5);
  wm.start_unplaced();
  const GameState set = game_in(PlayState::kSet);
  wm.update(Percepts(), Odometry{}, set, 0);
  const Pose2D expected = kickoff_pose(field, id, true, set.kickoff_team == id.team);
  EXPECT_NEAR(wm.state().pose.x_m, expected.x_m, 0.05);
  EXPECT_NEAR(wm.state().pose.y_m, expected.y_m, 0.05);
  EXPECT_GT(wm.state().pose_confidence, 500.0);
}

TEST(LocalisedWorldModel, UnseenBallStaysAtItsFieldPointAndLandmarksFollowThePose) {
  const FieldModel field;
  const RobotId id{TeamColour::kRed, 2};
  LocalisedWorldModel wm(id, field, def_of(LocalisationMethod::kSeed), 1);
  wm.update(Percepts(), Odometry(), game_in(PlayState::kSet), 0);
  Percepts seen;
  seen.ball.seen = true;
  seen.ball.position_m = {0.5, 0.1};
  seen.ball.confidence = 900.0;
  wm.update(seen, Odometry(), game_in(PlayState::kPlaying), 1);
  const Vec2 ball_field = wm.state().ball.field_m;
  ASSERT_TRUE(wm.state().ball.known);
  EXPECT_NEAR((ball_field - wm.state().pose.to_parent({0.5, 0.1})).norm(), 0.0, 1e-9);
  for (int t = 2; t < 12; ++t) wm.update(Percepts(), Odometry{0.01, 0.0, 0.02}, game_in(PlayState::kPlaying), t);
  const WorldState& s = wm.state();
  EXPECT_TRUE(s.ball.known);
  EXPECT_FALSE(s.ball.seen_now);
  EXPECT_NEAR((s.ball.field_m - ball_field).norm(), 0.0, 1e-9);
  EXPECT_NEAR((s.ball.relative_m - s.pose.to_relative(ball_field)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s.ball.age_s, 10 * kTickS, 1e-9);
  EXPECT_NEAR(s.pose.x_m - kickoff_pose(field, id, true, true).x_m, 0.1, 0.02);  // dead-reckoned 10 x 1 cm
  for (size_t i = 0; i < s.beacons.size(); ++i) {
    EXPECT_NEAR((s.beacons[i].relative_m - s.pose.to_relative(field.beacons()[i].position_m)).norm(), 0.0, 1e-9);
  }
  EXPECT_NEAR(s.target_goal.distance_m(), (s.pose.to_relative(field.goal_centre_m(GoalColour::kYellow))).norm(),
              1e-9);
  // The referee re-places the ball: forgotten on entering READY.
  wm.update(Percepts(), Odometry(), game_in(PlayState::kReady), 12);
  EXPECT_FALSE(wm.state().ball.known);
}

TEST(LocalisedWorldModel, ObstacleSightingsBecomeFieldPoints) {
  const FieldModel field;
  LocalisedWorldModel wm({TeamColour::kRed, 1}, field, def_of(LocalisationMethod::kSeed), 1);
  wm.update(Percepts(), Odometry(), game_in(PlayState::kSet), 0);
  wm.observe_obstacle(localisation::ObstacleId::kBlue, 0.5, 0.0);
  const ObstacleBelief& o = wm.state().obstacles[1];
  EXPECT_TRUE(o.known);
  EXPECT_EQ(o.observations, 1);
  EXPECT_NEAR((o.field_m - wm.state().pose.to_parent({0.5, 0.0})).norm(), 0.0, 1e-9);
  EXPECT_FALSE(wm.state().obstacles[0].known);
}

TEST(MakeWorldModel, DeadReckoningIsTheFoundationModel) {
  const FieldModel field;
  auto dr = make_world_model({TeamColour::kRed, 2}, field, def_of(LocalisationMethod::kDeadReckoning), 1);
  EXPECT_NE(dynamic_cast<DeadReckoningWorldModel*>(dr.get()), nullptr);
  auto mcl = make_world_model({TeamColour::kRed, 2}, field, def_of(LocalisationMethod::kMcl), 1);
  EXPECT_NE(dynamic_cast<LocalisedWorldModel*>(mcl.get()), nullptr);
}

}  // namespace
}  // namespace legged::robot
