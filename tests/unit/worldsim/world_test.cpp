// Behaviour of the physics core: determinism, ball rolling and bouncing,
// goals, robot driving and contacts, teleports, activity and pause.
#include "worldsim/physics/world.h"

#include <gtest/gtest.h>

#include <vector>

#include <cmath>
#include <memory>
#include <vector>

#include "common/core/rng.h"

namespace legged::worldsim {
namespace {

using Commands = std::array<RobotCommand, kMaxRobots>;

// Kinematics tests run without walk slip, so commanded motion is exact.
// They drive bodies by the direct walk (legs off, `worldsim --legs off`);
// bodies moved by their legs, the default, are tested in
// leg_locomotion_test.cpp.
std::unique_ptr<World> make_world(uint64_t seed = 1, bool slip = false) {
  WorldDef def;
  def.seed = seed;
  def.physics.legs_move_bodies = false;
  if (!slip) {
    def.physics.walk_speed_noise_fraction = 0.0;
    def.physics.walk_turn_noise_fraction = 0.0;
  }
  return std::make_unique<World>(def);
}

// A world with only robot `keep` on the field and the ball out of its way.
std::unique_ptr<World> world_with_one_robot(int keep, const Pose2D& pose, uint64_t seed = 1, bool slip = false) {
  auto w = make_world(seed, slip);
  for (int i = 0; i < kMaxRobots; ++i) {
    if (i != keep) w->set_active(i, false);
  }
  w->place_robot(keep, pose);
  w->place_ball({-1.2, -0.8});
  return w;
}

RobotCommand walk(double fwd, double left, double turn) {
  RobotCommand c;
  c.present = true;
  c.forward_mps = fwd;
  c.left_mps = left;
  c.turn_radps = turn;
  return c;
}

void run(World* w, const Commands& c, int ticks) {
  for (int t = 0; t < ticks; ++t) w->step(c);
}

TEST(WorldTest, SameCommandsGiveIdenticalHashSequences) {
  auto a = make_world(7), b = make_world(7);
  RngStream rng(7, RngEntity::kWorld);
  const uint64_t initial = a->state_hash();
  ASSERT_EQ(initial, b->state_hash());
  a->place_ball({-0.3, 0.3});
  b->place_ball({-0.3, 0.3});
  for (int t = 0; t < 500; ++t) {
    Commands c;
    for (auto& cmd : c) {
      cmd.present = rng.bernoulli(0.9);
      cmd.forward_mps = rng.uniform(-0.1, 0.25);
      cmd.left_mps = rng.uniform(-0.15, 0.15);
      cmd.turn_radps = rng.uniform(-2.5, 2.5);
      cmd.head_tilt_rad = rng.uniform(-1.5, 0.1);
      cmd.head_pan_rad = rng.uniform(-1.7, 1.7);
    }
    a->step(c);
    b->step(c);
    ASSERT_EQ(a->state_hash(), b->state_hash()) << "tick " << t;
  }
  EXPECT_NE(a->state_hash(), initial);
  EXPECT_EQ(a->tick(), 500);
  EXPECT_NEAR(a->sim_time_s(), 20.0, 1e-9);
}

TEST(WorldTest, DifferentCommandsGiveDifferentHashes) {
  auto a = make_world(), b = make_world();
  Commands ca, cb;
  ca[0] = walk(0.1, 0, 0);
  cb[0] = walk(0.1, 0, 0.1);
  a->step(ca);
  b->step(cb);
  EXPECT_NE(a->state_hash(), b->state_hash());
}

TEST(WorldTest, BallGivenVelocityRollsSlowsAndStops) {
  auto w = make_world();
  w->place_ball({0.25, -0.8});  // a lane clear of the kick-off placement
  w->set_ball_velocity({0.0, 0.6});
  double last_speed = w->ball().velocity_mps.norm();
  for (int t = 0; t < 250; ++t) {
    w->step({});
    const double speed = w->ball().velocity_mps.norm();
    EXPECT_LE(speed, last_speed + 1e-6) << "tick " << t;
    last_speed = speed;
  }
  EXPECT_EQ(w->ball().velocity_mps.x, 0.0);
  EXPECT_EQ(w->ball().velocity_mps.y, 0.0);
  const Vec2 rest = w->ball().position_m;
  EXPECT_GT(rest.y, -0.8 + 0.3);  // it did roll
  EXPECT_LT(rest.y, 0.3);         // and slowed well before crossing the field
  EXPECT_NEAR(rest.x, 0.25, 1e-4);
  run(w.get(), {}, 25);
  EXPECT_EQ(w->ball().position_m.y, rest.y);
}

TEST(WorldTest, BallShotAtSideWallBouncesBackAndStaysInside) {
  auto w = make_world();
  const FieldModel& f = w->def().field;
  w->place_ball({0.25, 0.5});
  w->set_ball_velocity({0.0, 1.5});
  bool bounced = false;
  double max_y = 0.0;
  for (int t = 0; t < 200; ++t) {
    w->step({});
    max_y = std::max(max_y, w->ball().position_m.y);
    if (w->ball().velocity_mps.y < -0.2) bounced = true;
    ASSERT_TRUE(f.inside_field(w->ball().position_m)) << "tick " << t;
  }
  EXPECT_TRUE(bounced);
  EXPECT_LT(max_y, f.half_width_m() - f.def().ball_diameter_m / 2 + 0.005);
  EXPECT_GT(max_y, f.half_width_m() - f.def().ball_diameter_m / 2 - 0.05);  // it reached the wall
  EXPECT_LT(w->ball().position_m.y, max_y - 0.1);                           // and came back
}

TEST(WorldTest, BallShotIntoYellowGoalEndsInGoalAndStays) {
  auto w = make_world();
  w->set_active(3, false);  // the blue goalie would stop the shot
  w->place_ball({0.9, 0.05});
  w->set_ball_velocity({2.0, 0.0});
  EXPECT_FALSE(w->ball_in_goal().has_value());
  run(w.get(), {}, 50);
  for (int t = 0; t < 200; ++t) {
    w->step({});
    ASSERT_TRUE(w->ball_in_goal().has_value()) << "tick " << t;
    ASSERT_EQ(*w->ball_in_goal(), GoalColour::kYellow);
  }
  EXPECT_LE(w->ball().position_m.x, w->def().field.half_length_m() + w->def().field.def().goal_depth_m);
}

TEST(WorldTest, BallShotIntoBlueGoalIsBlue) {
  auto w = make_world();
  w->set_active(0, false);
  w->place_ball({-0.9, -0.1});
  w->set_ball_velocity({-2.0, 0.0});
  run(w.get(), {}, 100);
  ASSERT_TRUE(w->ball_in_goal().has_value());
  EXPECT_EQ(*w->ball_in_goal(), GoalColour::kBlue);
}

TEST(WorldTest, RobotCommandedForwardMovesAlongItsHeading) {
  const double heading = 0.5;
  auto w = world_with_one_robot(1, {0.0, 0.0, heading});
  Commands c;
  c[1] = walk(0.1, 0.0, 0.0);
  run(w.get(), c, 50);  // 2 s
  const Pose2D p = w->robot(1).pose;
  const Vec2 rel = Vec2{p.x_m, p.y_m}.rotated(-heading);
  EXPECT_NEAR(rel.x, 0.2, 0.01);
  EXPECT_NEAR(rel.y, 0.0, 0.002);
  EXPECT_NEAR(p.heading_rad, heading, 0.002);
  EXPECT_NEAR(w->robot(1).velocity_mps.norm(), 0.1, 0.002);
}

TEST(WorldTest, WalkSlipVariesWithTheSeedButAveragesToTheCommand) {
  double sum = 0.0;
  std::vector<double> distances;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    auto w = world_with_one_robot(1, {-1.0, 0.0, 0.0}, seed, /*slip=*/true);
    Commands c;
    c[1] = walk(0.1, 0.0, 0.0);
    run(w.get(), c, 250);  // 10 s at 0.1 m/s
    distances.push_back(w->robot(1).pose.x_m + 1.0);
    sum += distances.back();
  }
  for (size_t i = 1; i < distances.size(); ++i) EXPECT_NE(distances[i], distances[0]);
  // 250 draws of 8 % slip each: the mean achieved distance stays within 2 %.
  EXPECT_NEAR(sum / distances.size(), 1.0, 0.02);
}

TEST(WorldTest, RobotSidestepsLeftInBodyFrame) {
  auto w = world_with_one_robot(1, {0.0, 0.0, kPi / 2});
  Commands c;
  c[1] = walk(0.0, 0.1, 0.0);
  run(w.get(), c, 25);  // 1 s: left of a robot facing +y is -x
  EXPECT_NEAR(w->robot(1).pose.x_m, -0.1, 0.01);
  EXPECT_NEAR(w->robot(1).pose.y_m, 0.0, 0.002);
}

TEST(WorldTest, WalkCommandIsCappedByWalkLimits) {
  auto w = world_with_one_robot(1, {-0.5, 0.0, 0.0});
  Commands c;
  c[1] = walk(5.0, 0.0, 0.0);
  run(w.get(), c, 25);
  EXPECT_NEAR(w->robot(1).pose.x_m, -0.5 + w->def().robot.walk.max_forward_mps, 0.01);
}

TEST(WorldTest, RobotDrivingIntoWallIsStoppedByIt) {
  auto w = world_with_one_robot(1, {0.0, 0.6, kPi / 2});
  Commands c;
  c[1] = walk(0.2, 0.0, 0.0);
  const double stop_y = w->def().field.half_width_m() - w->def().robot.body.length_m / 2;
  for (int t = 0; t < 125; ++t) {
    w->step(c);
    ASSERT_LT(w->robot(1).pose.y_m, stop_y + 0.005) << "tick " << t;
  }
  EXPECT_GT(w->robot(1).pose.y_m, stop_y - 0.03);  // it got there
  EXPECT_LT(std::abs(w->robot(1).velocity_mps.y), 0.02);
}

TEST(WorldTest, RobotsPushEachOtherBack) {
  auto w = make_world();
  for (int i : {0, 2, 3, 5}) w->set_active(i, false);
  w->place_ball({-1.2, -0.8});
  w->place_robot(1, {-0.3, 0.0, 0.0});
  w->place_robot(4, {0.3, 0.0, kPi});
  Commands c;
  c[1] = walk(0.2, 0.0, 0.0);
  c[4] = walk(0.2, 0.0, 0.0);
  run(w.get(), c, 75);
  const double gap = w->robot(4).pose.x_m - w->robot(1).pose.x_m;
  EXPECT_GT(gap, w->def().robot.body.length_m - 0.005);                 // they never pass through each other
  EXPECT_LT(gap, w->def().robot.body.length_m + 0.05);                  // they met
  EXPECT_NEAR(w->robot(1).pose.x_m + w->robot(4).pose.x_m, 0.0, 0.02);  // equal pushes
}

TEST(WorldTest, RobotTurnsAtCommandedRate) {
  auto w = world_with_one_robot(1, {0.0, 0.0, 0.0});
  Commands c;
  c[1] = walk(0.0, 0.0, 1.0);
  run(w.get(), c, 25);
  EXPECT_NEAR(w->robot(1).pose.heading_rad, 1.0, 0.06);
  EXPECT_NEAR(w->robot(1).pose.x_m, 0.0, 1e-3);
  run(w.get(), c, 75);  // 4 s total: heading wraps into (-pi, pi]
  EXPECT_NEAR(w->robot(1).pose.heading_rad, normalize_angle_rad(4.0 - 0.05), 0.06);
}

TEST(WorldTest, AbsentCommandStandsStill) {
  auto w = world_with_one_robot(1, {0.0, 0.0, 0.0});
  Commands c;
  c[1] = walk(0.2, 0.0, 0.0);
  run(w.get(), c, 25);
  EXPECT_TRUE(w->robot(1).answered);
  run(w.get(), {}, 10);
  EXPECT_FALSE(w->robot(1).answered);
  const double x = w->robot(1).pose.x_m;
  run(w.get(), {}, 25);
  EXPECT_NEAR(w->robot(1).pose.x_m, x, 1e-4);
}

TEST(WorldTest, RobotPushesBallByContact) {
  auto w = world_with_one_robot(1, {0.0, 0.0, 0.0});
  w->place_ball({0.25, 0.0});
  Commands c;
  c[1] = walk(0.2, 0.0, 0.0);
  run(w.get(), c, 50);
  EXPECT_GT(w->ball().position_m.x, 0.4);
}

TEST(WorldTest, HeadMovesAtServoSpeedAndIsClamped) {
  auto w = make_world();
  const HeadDef& head = w->def().robot.head;
  Commands c;
  c[0].present = true;
  c[0].head_tilt_rad = -5.0;
  c[0].head_pan_rad = 0.1;
  w->step(c);
  EXPECT_NEAR(w->robot(0).head_tilt_rad, -head.max_speed_radps * kTickS, 1e-9);
  EXPECT_NEAR(w->robot(0).head_pan_rad, 0.1, 1e-9);
  run(w.get(), c, 25);
  EXPECT_DOUBLE_EQ(w->robot(0).head_tilt_rad, head.tilt_min_rad);
}

TEST(WorldTest, StartsWithTeamsInOwnHalvesAndBallAtCentre) {
  auto w = make_world();
  EXPECT_EQ(w->tick(), 0);
  EXPECT_EQ(w->ball().position_m.x, 0.0);
  EXPECT_EQ(w->ball().position_m.y, 0.0);
  for (int i = 0; i < kMaxRobots; ++i) {
    const RobotState& r = w->robot(i);
    EXPECT_EQ(r.id.wire(), i);
    EXPECT_TRUE(r.active);
    if (r.id.team == TeamColour::kRed) {
      EXPECT_LT(r.pose.x_m, 0.0);
    } else {
      EXPECT_GT(r.pose.x_m, 0.0);
    }
  }
}

TEST(WorldTest, PlaceTeleportsAndZeroesVelocities) {
  auto w = world_with_one_robot(1, {0.0, 0.0, 0.0});
  Commands c;
  c[1] = walk(0.2, 0.0, 1.0);
  w->set_ball_velocity({1.0, 0.0});
  run(w.get(), c, 5);
  w->place_robot(1, {0.5, -0.4, 2.0});
  w->place_ball({-0.2, 0.3});
  EXPECT_NEAR(w->robot(1).pose.x_m, 0.5, 1e-6);
  EXPECT_NEAR(w->robot(1).pose.y_m, -0.4, 1e-6);
  EXPECT_NEAR(w->robot(1).pose.heading_rad, 2.0, 1e-6);
  EXPECT_EQ(w->robot(1).velocity_mps.norm(), 0.0);
  EXPECT_EQ(w->robot(1).omega_radps, 0.0);
  EXPECT_NEAR(w->ball().position_m.x, -0.2, 1e-6);
  EXPECT_EQ(w->ball().velocity_mps.norm(), 0.0);
}

TEST(WorldTest, InactiveRobotIsParkedOffFieldAndIgnoresCommands) {
  auto w = make_world();
  Commands c;
  c[2] = walk(0.2, 0.0, 0.0);
  w->set_active(2, false);
  const Pose2D parked = w->robot(2).pose;
  EXPECT_FALSE(w->robot(2).active);
  EXPECT_FALSE(w->def().field.inside_field(parked.position()));
  run(w.get(), c, 25);
  EXPECT_EQ(w->robot(2).pose.x_m, parked.x_m);
  EXPECT_EQ(w->robot(2).pose.y_m, parked.y_m);
  // Re-activated, it can be placed and driven again.
  w->set_active(2, true);
  EXPECT_TRUE(w->robot(2).active);
  w->place_robot(2, {0.0, -0.75, 0.0});
  run(w.get(), c, 25);
  EXPECT_NEAR(w->robot(2).pose.x_m, 0.2, 0.01);
}

TEST(WorldTest, PausedWorldAdvancesTickButFreezesPhysics) {
  auto w = world_with_one_robot(1, {0.0, 0.0, 0.0});
  Commands c;
  c[1] = walk(0.2, 0.0, 0.0);
  w->set_ball_velocity({0.5, 0.0});
  w->step(c);
  w->set_paused(true);
  EXPECT_TRUE(w->paused());
  const uint64_t frozen_ball = static_cast<uint64_t>(w->ball().position_m.x * 1e9);
  const double x = w->robot(1).pose.x_m;
  const int64_t t0 = w->tick();
  run(w.get(), c, 10);
  EXPECT_EQ(w->tick(), t0 + 10);
  EXPECT_EQ(w->robot(1).pose.x_m, x);
  EXPECT_EQ(static_cast<uint64_t>(w->ball().position_m.x * 1e9), frozen_ball);
  w->set_paused(false);
  run(w.get(), c, 5);
  EXPECT_GT(w->robot(1).pose.x_m, x + 0.02);
}

}  // namespace
}  // namespace legged::worldsim
