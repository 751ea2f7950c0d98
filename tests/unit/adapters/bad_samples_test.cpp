// Bad samples arriving over DDS are refused with a reason, never passed on:
// a robot's command with NaN or an absurd step period, a sensor frame with
// an unknown colour or blob bounds outside the image, a malformed
// GameState, a TeamMessage with a bad robot id or team (the conversion) or
// with NaN/absurd content (the mailbox).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/dds/game_msg.h"
#include "sensorPubSubTypes.h"
#include "robot/app/robot_msg.h"
#include "teamcomm/dds/team_msg.h"
#include "teamcomm/team_mailbox.h"
#include "worldsim/app/msg_convert.h"

namespace legged {
namespace {

msg::ActuatorCommand walking_command() {
  msg::ActuatorCommand c;
  c.robot_id(2);
  c.tick(7);
  c.walk().walk_type(1);
  c.walk().forward_m_per_step(0.08f);
  c.walk().step_period_s(0.64f);
  return c;
}

TEST(BadSamples, ValidCommandBecomesBodyVelocity) {
  std::string why;
  const auto rc = worldsim::to_robot_command(walking_command(), &why);
  ASSERT_TRUE(rc.has_value()) << why;
  EXPECT_NEAR(rc->forward_mps, 0.125, 1e-6);
  EXPECT_TRUE(rc->present);
}

TEST(BadSamples, CommandWithNanOrAbsurdPeriodIsRefused) {
  std::string why;
  auto c = walking_command();
  c.walk().forward_m_per_step(std::numeric_limits<float>::quiet_NaN());
  EXPECT_FALSE(worldsim::to_robot_command(c, &why).has_value());
  EXPECT_NE(why.find("not a finite number"), std::string::npos);
  c = walking_command();
  c.frames()[4].head_pan_rad(std::numeric_limits<float>::infinity());
  EXPECT_FALSE(worldsim::to_robot_command(c, &why).has_value());
  c = walking_command();
  c.walk().step_period_s(-1.0f);
  EXPECT_FALSE(worldsim::to_robot_command(c, &why).has_value());
  EXPECT_NE(why.find("step_period_s"), std::string::npos);
}

TEST(BadSamples, LegFramesAndWalkTypeReachTheWorldAndNanLegsAreRefused) {
  std::string why;
  auto c = walking_command();
  c.walk().walk_type(2);
  for (int k = 0; k < 5; ++k) c.frames()[k].leg_rad()[4] = 0.1f * static_cast<float>(k + 1);
  const auto rc = worldsim::to_robot_command(c, &why);
  ASSERT_TRUE(rc.has_value()) << why;
  EXPECT_TRUE(rc->has_leg_frames);
  EXPECT_EQ(rc->walk_type, WalkType::kKick);
  EXPECT_NEAR(rc->leg_frames[0][4], 0.1, 1e-6);
  EXPECT_NEAR(rc->leg_frames[4][4], 0.5, 1e-6);
  c.frames()[3].leg_rad()[7] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(worldsim::to_robot_command(c, &why).has_value());
  EXPECT_NE(why.find("leg joint 7"), std::string::npos);
}

TEST(BadSamples, KickAndHeadOnlyDoNotMoveTheBody) {
  std::string why;
  auto c = walking_command();
  c.walk().walk_type(2);
  const auto rc = worldsim::to_robot_command(c, &why);
  ASSERT_TRUE(rc.has_value());
  EXPECT_EQ(rc->forward_mps, 0.0);
}

msg::SensorFrame frame_with_blob(uint8_t colour, uint16_t x_max) {
  msg::SensorFrame f;
  f.robot_id(0);
  f.tick(3);
  f.camera().mode(msg::CAMERA_MODE_BLOBS);  // blobs only: no YUV bytes expected
  f.camera().width_px(88);
  f.camera().height_px(60);
  msg::Blob b;
  b.colour(colour);
  b.x_min_px(10);
  b.x_max_px(x_max);
  b.y_min_px(5);
  b.y_max_px(9);
  b.pixel_count(20);
  b.centroid_x_px(12.0f);
  b.centroid_y_px(7.0f);
  f.camera().blobs().push_back(b);
  return f;
}

TEST(BadSamples, SensorFrameWithUnknownColourOrOutOfImageBlobIsRefused) {
  robot::RobotInputs in;
  std::string why;
  EXPECT_TRUE(robot::from_sensor_frame(frame_with_blob(1, 20), &in, &why)) << why;
  ASSERT_EQ(in.blobs.size(), 1u);
  EXPECT_EQ(in.blobs[0].colour, ColourClass::kOrange);
  EXPECT_FALSE(robot::from_sensor_frame(frame_with_blob(200, 20), &in, &why));
  EXPECT_NE(why.find("not a colour class"), std::string::npos);
  EXPECT_FALSE(robot::from_sensor_frame(frame_with_blob(1, 88), &in, &why));
  EXPECT_NE(why.find("outside"), std::string::npos);
  auto f = frame_with_blob(1, 20);
  f.joints().head_tilt_rad(std::numeric_limits<float>::quiet_NaN());
  EXPECT_FALSE(robot::from_sensor_frame(f, &in, &why));
}

TEST(BadSamples, MalformedGameStateIsRefused) {
  GameState g;
  g.half = 1;
  msg::GameState m;
  to_msg(g, &m);
  GameState back;
  EXPECT_TRUE(from_msg(m, &back));
  m.half(3);
  EXPECT_FALSE(from_msg(m, &back));
  to_msg(g, &m);
  m.kickoff_team(7);
  EXPECT_FALSE(from_msg(m, &back));
}

msg::TeamMessage red2_team_message() {
  teamcomm::TeamReport r;
  r.sender = RobotId{TeamColour::kRed, 2};
  r.tick = 13;
  r.pose = {0.4, -0.2, 1.5};
  r.pose_confidence = 700;
  r.ball_known = true;
  r.ball_m = {1.0, 0.5};
  r.ball_confidence = 900;
  r.ball_age_s = 0.25;
  r.role = teamcomm::Role::kForward;
  r.intention = teamcomm::Intention::kGoingForBall;
  msg::TeamMessage m;
  teamcomm::to_team_message(r, &m);
  return m;
}

TEST(BadSamples, TeamMessageRoundTripsThroughTheWireForm) {
  teamcomm::TeamReport back;
  teamcomm::MessageFault fault;
  ASSERT_TRUE(teamcomm::from_team_message(red2_team_message(), &back, &fault)) << fault.detail;
  EXPECT_EQ(back.sender, (RobotId{TeamColour::kRed, 2}));
  EXPECT_EQ(back.tick, 13);
  EXPECT_DOUBLE_EQ(back.pose.heading_rad, 1.5);
  EXPECT_DOUBLE_EQ(back.ball_m.y, 0.5);
  EXPECT_FLOAT_EQ(static_cast<float>(back.ball_age_s), 0.25f);
  EXPECT_EQ(back.intention, teamcomm::Intention::kGoingForBall);
}

TEST(BadSamples, TeamMessageWithBadIdOrTeamIsRefusedWithItsCause) {
  teamcomm::TeamReport back;
  teamcomm::MessageFault fault;
  auto m = red2_team_message();
  m.robot_id(6);
  EXPECT_FALSE(teamcomm::from_team_message(m, &back, &fault));
  EXPECT_EQ(fault.cause, "robot id out of range");
  EXPECT_NE(fault.detail.find("robot id 6 is not 0..5"), std::string::npos) << fault.detail;
  m = red2_team_message();
  m.team(1);  // robot id 1 is red-2
  EXPECT_FALSE(teamcomm::from_team_message(m, &back, &fault));
  EXPECT_EQ(fault.cause, "team mismatch");
  m = red2_team_message();
  m.team(9);
  EXPECT_FALSE(teamcomm::from_team_message(m, &back, &fault));
  EXPECT_EQ(fault.cause, "unknown team");
}

TEST(BadSamples, TeamMessageWithNanOrAbsurdContentConvertsButTheMailboxRefusesIt) {
  const teamcomm::MailboxPolicy policy = teamcomm::MailboxPolicy::from(TeamcommDef{}, FieldModel());
  teamcomm::TeamMailbox red1(RobotId{TeamColour::kRed, 1}, policy);
  auto refused = [&](const msg::TeamMessage& m) {
    teamcomm::TeamReport r;
    teamcomm::MessageFault fault;
    EXPECT_TRUE(teamcomm::from_team_message(m, &r, &fault)) << fault.detail;
    teamcomm::Refusal why = teamcomm::Refusal::kNone;
    EXPECT_FALSE(red1.accept(r, &why));
    return why;
  };
  auto m = red2_team_message();
  m.pose().x_m(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(refused(m), teamcomm::Refusal::kNotFinite);
  m = red2_team_message();
  m.ball_age_s(std::numeric_limits<float>::infinity());
  EXPECT_EQ(refused(m), teamcomm::Refusal::kNotFinite);
  m = red2_team_message();
  m.pose_confidence(5000);
  EXPECT_EQ(refused(m), teamcomm::Refusal::kOutOfRange);
  m = red2_team_message();
  m.role(9);
  EXPECT_EQ(refused(m), teamcomm::Refusal::kOutOfRange);
  m = red2_team_message();
  m.robot_id(4);  // blue-2, well formed, but not our team
  m.team(1);
  EXPECT_EQ(refused(m), teamcomm::Refusal::kOtherTeam);
  EXPECT_TRUE(red1.deliver(100).empty());
}

}  // namespace
}  // namespace legged
