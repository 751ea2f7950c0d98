// Scripted robots on the set-piece engine (engine/session.h): the script
// gets the robot's inputs off its SensorFrame each tick, and its outputs
// reach the world as the wire carries a robot's answer; an answer the world
// refuses is an error of the step.
#include "engine/session.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/config/config_paths.h"

namespace legged::engine {
namespace {

SessionDef scripted_def(std::function<robot::RobotOutputs(const robot::RobotInputs&, int64_t)> script) {
  SessionDef def;
  def.world.field = *FieldModel::load(config_dir() + "/field.yaml");
  def.world.robot = *RobotModel::load(config_dir() + "/robot.yaml");
  def.ball_m = {0.5, 0.5};
  ScriptedRobotDef r;
  r.id = RobotId{TeamColour::kRed, 1};
  r.pose = {-0.5, 0.0, 0.0};
  r.script = std::move(script);
  def.scripted.push_back(std::move(r));
  return def;
}

const auto kNoGame = [](RobotId, int64_t) { return GameState(); };

TEST(Session, AScriptedRobotIsAnsweredEveryTickAndItsHeadTurnsAsItAsks) {
  std::vector<int64_t> ticks;
  double last_seen_pan = -1.0;
  Session s(scripted_def([&](const robot::RobotInputs& in, int64_t tick) {
    ticks.push_back(tick);
    last_seen_pan = in.joints.head_pan_rad;
    robot::RobotOutputs out;
    for (auto& f : out.frames) f.head_pan_rad = 0.5;
    return out;
  }));
  for (int t = 0; t < 25; ++t) ASSERT_TRUE(s.step(kNoGame).ok());
  ASSERT_EQ(ticks.size(), 25u);
  for (size_t i = 0; i < ticks.size(); ++i) EXPECT_EQ(ticks[i], static_cast<int64_t>(i));
  EXPECT_NEAR(s.world().robot(0).head_pan_rad, 0.5, 1e-6);  // the world turned it
  EXPECT_NEAR(last_seen_pan, 0.5, 0.05);                     // and the frame said so
  EXPECT_NE(s.inputs(0), nullptr);
  EXPECT_EQ(s.brain(0), nullptr);
  EXPECT_EQ(s.inputs(1), nullptr);  // not in the set piece
}

TEST(Session, AScriptedAnswerTheWorldRefusesIsAnError) {
  Session s(scripted_def([](const robot::RobotInputs&, int64_t) {
    robot::RobotOutputs out;
    out.frames[2].leg_rad[4] = std::numeric_limits<double>::quiet_NaN();
    return out;
  }));
  const Status st = s.step(kNoGame);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("command of red-1 refused"), std::string::npos) << st.message();
}

}  // namespace
}  // namespace legged::engine
