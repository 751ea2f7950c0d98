// The whole onboard cycle: perceive -> world model -> behaviour -> motion.
#include "robot/core/robot_brain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/unit/robot/synthetic_camera.h"
#include "tests/unit/robot/committed_robot_distance.h"

namespace legged::robot {
namespace {

using testing::SyntheticCamera;

bool same(const JointAngles& a, const JointAngles& b) {
  return a.leg_rad == b.leg_rad && a.head_tilt_rad == b.head_tilt_rad && a.head_pan_rad == b.head_pan_rad &&
         a.head_roll_rad == b.head_roll_rad && a.mouth_rad == b.mouth_rad;
}

bool same(const RobotOutputs& a, const RobotOutputs& b) {
  for (size_t k = 0; k < a.frames.size(); ++k) {
    if (!same(a.frames[k], b.frames[k])) return false;
  }
  const WalkCommand &x = a.walk, &y = b.walk;
  return x.walk_type == y.walk_type && x.forward_m_per_step == y.forward_m_per_step &&
         x.left_m_per_step == y.left_m_per_step && x.turn_ccw_rad_per_step == y.turn_ccw_rad_per_step &&
         x.step_period_s == y.step_period_s && x.head_type == y.head_type && x.head_tilt_rad == y.head_tilt_rad &&
         x.head_pan_rad == y.head_pan_rad && x.mouth_rad == y.mouth_rad && a.odometry.dx_m == b.odometry.dx_m &&
         a.odometry.dy_m == b.odometry.dy_m && a.odometry.dheading_rad == b.odometry.dheading_rad &&
         a.belief.pose.x_m == b.belief.pose.x_m && a.belief.pose.y_m == b.belief.pose.y_m &&
         a.belief.pose.heading_rad == b.belief.pose.heading_rad &&
         a.belief.pose_confidence == b.belief.pose_confidence && a.belief.ball_known == b.belief.ball_known &&
         a.belief.ball_m.x == b.belief.ball_m.x && a.belief.ball_m.y == b.belief.ball_m.y &&
         a.belief.ball_confidence == b.belief.ball_confidence && a.skill == b.skill;
}

// A scripted input sequence: SET, then PLAYING with a ball that wanders in
// front, disappears for a while and comes back; the head reading sweeps.
std::vector<RobotInputs> scripted_inputs(const RobotModel& model, const FieldModel& field, int n) {
  std::vector<RobotInputs> inputs;
  const double r = field.def().ball_diameter_m / 2;
  for (int t = 0; t < n; ++t) {
    RobotInputs in;
    in.tick = t;
    in.game.tick = t;
    in.game.state = t < 10 ? PlayState::kSet : PlayState::kPlaying;
    in.joints.head_tilt_rad = -0.3 + 0.1 * std::sin(t * 0.1);
    in.joints.head_pan_rad = 0.5 * std::sin(t * 0.07);
    const bool ball_visible = t < 80 || t > 140;
    if (ball_visible) {
      SyntheticCamera cam(model, in.joints.head_tilt_rad, in.joints.head_pan_rad);
      cam.add_sphere({0.5 + 0.2 * std::sin(t * 0.05), 0.3 * std::sin(t * 0.07), r}, r, ColourClass::kOrange);
      in.blobs = cam.render();
    }
    inputs.push_back(in);
  }
  return inputs;
}

TEST(RobotBrain, TwoBrainsFedTheSame200InputsGiveIdenticalOutputs) {
  const RobotModel model;
  const FieldModel field;
  TeamConfig team;
  team.walk.motion = WalkMotion::kThin;  // the PWalk stage has its own test below
  const std::vector<RobotInputs> inputs = scripted_inputs(model, field, 200);
  RobotBrain a({TeamColour::kBlue, 2}, team, model, field, testing::committed_robot_distance(), 42);
  RobotBrain b({TeamColour::kBlue, 2}, team, model, field, testing::committed_robot_distance(), 42);
  int differing = 0, moving = 0;
  std::vector<std::string> skills;
  for (const RobotInputs& in : inputs) {
    const RobotOutputs oa = a.step(in), ob = b.step(in);
    if (!same(oa, ob)) ++differing;
    if (oa.odometry.dx_m != 0.0 || oa.odometry.dheading_rad != 0.0) ++moving;
    if (skills.empty() || skills.back() != oa.skill) skills.push_back(oa.skill);
  }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(moving, 100);  // the script exercises the moving paths, not just standing
  EXPECT_EQ(skills.front(), "stand");
  EXPECT_NE(std::find(skills.begin(), skills.end(), "search"), skills.end());
}

TEST(RobotBrain, PWalkStageWalksOnItsLegsAndIsDeterministic) {
  const RobotModel model;
  const FieldModel field;
  const TeamConfig team;
  ASSERT_EQ(team.walk.motion, WalkMotion::kPWalk);  // the default stage
  const std::vector<RobotInputs> inputs = scripted_inputs(model, field, 200);
  RobotBrain a({TeamColour::kBlue, 2}, team, model, field, testing::committed_robot_distance(), 42);
  RobotBrain b({TeamColour::kBlue, 2}, team, model, field, testing::committed_robot_distance(), 42);
  int differing = 0, moving = 0, legs_moving = 0;
  std::array<double, 12> last_legs{};
  for (const RobotInputs& in : inputs) {
    const RobotOutputs oa = a.step(in), ob = b.step(in);
    if (!same(oa, ob)) ++differing;
    if (oa.odometry.dx_m != 0.0 || oa.odometry.dheading_rad != 0.0) ++moving;
    if (oa.frames[4].leg_rad != last_legs) ++legs_moving;
    last_legs = oa.frames[4].leg_rad;
  }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(moving, 100);
  EXPECT_GT(legs_moving, 100);  // PWalk's legs step, unlike the thin stage's fixed stance
}

TEST(RobotBrain, BallAheadWhilePlayingWalksAtItAndReportsItsOdometry) {
  const RobotModel model;
  const FieldModel field;
  TeamConfig team;  // red attacks yellow; kick-off pose faces +x
  team.walk.motion = WalkMotion::kThin;  // its odometry is the commanded speed, checked below
  RobotBrain brain({TeamColour::kRed, 2}, team, model, field, testing::committed_robot_distance(), 1);
  const double r = field.def().ball_diameter_m / 2;
  RobotInputs in;
  in.game.state = PlayState::kPlaying;
  in.joints.head_tilt_rad = -0.3;
  SyntheticCamera cam(model, in.joints.head_tilt_rad, 0.0);
  cam.add_sphere({0.6, 0.0, r}, r, ColourClass::kOrange);
  in.blobs = cam.render();
  const RobotOutputs out = brain.step(in);
  EXPECT_EQ(out.skill, "push");
  EXPECT_GT(out.walk.forward_m_per_step, 0.0);
  EXPECT_NEAR(out.odometry.dx_m, out.walk.forward_m_per_step / out.walk.step_period_s * 0.04, 1e-12);
  EXPECT_TRUE(out.belief.ball_known);
  const Vec2 expected_ball = out.belief.pose.to_parent({0.6, 0.0});
  EXPECT_NEAR((out.belief.ball_m - expected_ball).norm(), 0.0, 0.04);
  // The head moves from its reading toward the commanded tilt.
  EXPECT_LT(std::abs(out.frames[4].head_tilt_rad - out.walk.head_tilt_rad),
            std::abs(in.joints.head_tilt_rad - out.walk.head_tilt_rad));
}

TEST(RobotBrain, ReactionTicksDelayWhatTheRobotActsOn) {
  const RobotModel model;
  const FieldModel field;
  TeamConfig team;
  team.reaction.delay_ticks = 3;
  RobotBrain brain({TeamColour::kRed, 3}, team, model, field, testing::committed_robot_distance(), 7);
  const double r = field.def().ball_diameter_m / 2;
  RobotInputs in;
  in.game.state = PlayState::kPlaying;
  SyntheticCamera cam(model, 0.0, 0.0);
  cam.add_sphere({0.9, 0.0, r}, r, ColourClass::kOrange);
  in.blobs = cam.render();
  std::vector<std::string> skills;
  for (int t = 0; t < 5; ++t) {
    in.tick = t;
    skills.push_back(brain.step(in).skill);
  }
  EXPECT_EQ(skills, (std::vector<std::string>{"search", "search", "search", "push", "push"}));
}

}  // namespace
}  // namespace legged::robot
