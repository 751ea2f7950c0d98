#include "worldsim/app/msg_convert.h"


namespace legged::worldsim {

static_assert(static_cast<int>(ControlKind::kPlaceRobot) == legged::msg::CONTROL_PLACE_ROBOT);
static_assert(static_cast<int>(ControlKind::kPlaceBall) == legged::msg::CONTROL_PLACE_BALL);
static_assert(static_cast<int>(ControlKind::kPause) == legged::msg::CONTROL_PAUSE);
static_assert(static_cast<int>(ControlKind::kResume) == legged::msg::CONTROL_RESUME);
static_assert(static_cast<int>(ControlKind::kSetActive) == legged::msg::CONTROL_SET_ACTIVE);
static_assert(static_cast<int>(ControlKind::kEnd) == legged::msg::CONTROL_END);
static_assert(static_cast<int>(ControlKind::kTickDone) == legged::msg::CONTROL_TICK_DONE);

WireCommand wire_command_of(const legged::msg::ActuatorCommand& cmd) {
  WireCommand w;
  for (int k = 0; k < kSubstepsPerTick; ++k) {
    for (int j = 0; j < 12; ++j) w.leg_rad[k][j] = cmd.frames()[k].leg_rad()[j];
  }
  const auto& walk = cmd.walk();
  w.walk_type = walk.walk_type();
  w.forward_m_per_step = walk.forward_m_per_step();
  w.left_m_per_step = walk.left_m_per_step();
  w.turn_ccw_rad_per_step = walk.turn_ccw_rad_per_step();
  w.step_period_s = walk.step_period_s();
  const auto& last = cmd.frames()[kSubstepsPerTick - 1];
  w.head_tilt_rad = last.head_tilt_rad();
  w.head_pan_rad = last.head_pan_rad();
  w.mouth_rad = last.mouth_rad();
  return w;
}

std::optional<RobotCommand> to_robot_command(const legged::msg::ActuatorCommand& cmd, std::string* why) {
  return to_robot_command(wire_command_of(cmd), why);
}

ControlInput control_input_of(const legged::msg::WorldControl& c) {
  ControlInput in;
  in.seq = c.seq();
  in.tick = c.tick();
  in.kind = static_cast<ControlKind>(c.type());
  in.robot_id = c.robot_id();
  in.x_m = c.pose().x_m();
  in.y_m = c.pose().y_m();
  in.heading_rad = c.pose().heading_rad();
  in.active = c.active();
  in.game_revision = c.game_revision();
  return in;
}

void fill_sensor_frame(const World& world, int wire_id, uint32_t game_revision, const BlobList& blobs, const SensorReadings& s,
                       legged::msg::SensorFrame* out) {
  const RobotModel& model = world.def().robot;
  out->robot_id(static_cast<uint16_t>(wire_id));
  out->tick(static_cast<int32_t>(world.tick()));
  out->game_revision(game_revision);
  auto& cam = out->camera();
  cam.mode(legged::msg::CAMERA_MODE_BLOBS);
  cam.width_px(static_cast<uint16_t>(model.camera.width_px));
  cam.height_px(static_cast<uint16_t>(model.camera.height_px));
  cam.yuv().clear();
  auto& out_blobs = cam.blobs();
  out_blobs.clear();
  for (const Blob& b : blobs) {
    if (out_blobs.size() >= 256) break;
    legged::msg::Blob m;
    m.colour(static_cast<uint8_t>(b.colour));
    m.x_min_px(static_cast<uint16_t>(b.x_min_px));
    m.y_min_px(static_cast<uint16_t>(b.y_min_px));
    m.x_max_px(static_cast<uint16_t>(b.x_max_px));
    m.y_max_px(static_cast<uint16_t>(b.y_max_px));
    m.pixel_count(b.pixel_count);
    m.centroid_x_px(static_cast<float>(b.centroid_x_px));
    m.centroid_y_px(static_cast<float>(b.centroid_y_px));
    out_blobs.push_back(m);
  }
  auto& j = out->joints();
  j.head_tilt_rad(static_cast<float>(s.head_tilt_rad));
  j.head_pan_rad(static_cast<float>(s.head_pan_rad));
  j.head_roll_rad(0.0f);
  j.mouth_rad(static_cast<float>(s.mouth_rad));
  for (int k = 0; k < 12; ++k) j.leg_rad()[k] = static_cast<float>(s.leg_rad[k]);
  out->ir_range_m(static_cast<float>(s.ir_range_m));
  out->chin_switch(s.chin_switch);
  out->back_switch(false);
  out->mouth_load(static_cast<float>(s.mouth_load));
}

void set_camera_image(int width_px, int height_px, const std::vector<uint8_t>& yuv, legged::msg::SensorFrame* out) {
  auto& cam = out->camera();
  cam.mode(legged::msg::CAMERA_MODE_IMAGE);
  cam.width_px(static_cast<uint16_t>(width_px));
  cam.height_px(static_cast<uint16_t>(height_px));
  cam.blobs().clear();
  cam.yuv().assign(yuv.begin(), yuv.end());
}

void fill_world_truth(const World& world, const std::array<bool, kMaxRobots>& answered, uint32_t controls_applied,
                      uint32_t game_revision, legged::msg::WorldTruth* out) {
  out->tick(static_cast<int32_t>(world.tick()));
  out->game_revision(game_revision);
  out->sim_time_s(world.sim_time_s());
  const BallState& ball = world.ball();
  out->ball_x_m(ball.position_m.x);
  out->ball_y_m(ball.position_m.y);
  out->ball_vx_mps(ball.velocity_mps.x);
  out->ball_vy_mps(ball.velocity_mps.y);
  auto& robots = out->robots();
  robots.clear();
  for (int id = 0; id < kMaxRobots; ++id) {
    const RobotState& r = world.robot(id);
    legged::msg::RobotTruth t;
    t.robot_id(static_cast<uint16_t>(id));
    t.pose().x_m(r.pose.x_m);
    t.pose().y_m(r.pose.y_m);
    t.pose().heading_rad(r.pose.heading_rad);
    t.vx_mps(r.velocity_mps.x);
    t.vy_mps(r.velocity_mps.y);
    t.omega_radps(r.omega_radps);
    t.active(r.active);
    t.answered(answered[id]);
    robots.push_back(t);
  }
  const auto goal = world.ball_in_goal();
  out->ball_in_goal(!goal ? legged::msg::GOAL_NONE
                          : (*goal == GoalColour::kYellow ? legged::msg::GOAL_YELLOW : legged::msg::GOAL_BLUE));
  out->paused(world.paused());
  out->controls_applied(controls_applied);
  out->state_hash(world.state_hash());
}

}  // namespace legged::worldsim
