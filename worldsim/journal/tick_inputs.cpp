#include "worldsim/journal/tick_inputs.h"

#include <cmath>
#include <initializer_list>

#include "worldsim/physics/walk_command.h"

namespace legged::worldsim {

namespace {

bool finite_all(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

std::optional<RobotCommand> to_robot_command(const WireCommand& w, std::string* why) {
  if (!finite_all({w.forward_m_per_step, w.left_m_per_step, w.turn_ccw_rad_per_step, w.step_period_s,
                   w.head_tilt_rad, w.head_pan_rad, w.mouth_rad})) {
    *why = "walk request or head target is not a finite number";
    return std::nullopt;
  }
  if (w.step_period_s < 0.0 || w.step_period_s > 10.0) {
    *why = "step_period_s " + std::to_string(w.step_period_s) + " is outside 0..10";
    return std::nullopt;
  }
  RobotCommand c;
  for (int k = 0; k < kSubstepsPerTick; ++k) {
    for (int j = 0; j < 12; ++j) {
      const double v = w.leg_rad[k][j];
      if (!std::isfinite(v)) {
        *why = "frame " + std::to_string(k) + " leg joint " + std::to_string(j) + " is not a finite number";
        return std::nullopt;
      }
      c.leg_frames[k][j] = v;
    }
  }
  c.has_leg_frames = true;
  c.present = true;
  set_walk_velocity(walk_type_from_octet(w.walk_type), w.forward_m_per_step, w.left_m_per_step, w.turn_ccw_rad_per_step,
                    w.step_period_s, &c);
  c.head_tilt_rad = w.head_tilt_rad;
  c.head_pan_rad = w.head_pan_rad;
  c.mouth_rad = w.mouth_rad;
  return c;
}

void apply_controls(const std::vector<ControlInput>& controls, World* world, LoopState* state) {
  for (const ControlInput& c : controls) {
    state->controls_applied = c.seq;
    const bool valid_robot = c.robot_id < kMaxRobots;
    const Pose2D pose{c.x_m, c.y_m, c.heading_rad};
    switch (c.kind) {
      case ControlKind::kPlaceRobot:
        if (valid_robot) world->place_robot(c.robot_id, pose);
        break;
      case ControlKind::kPlaceBall:
        world->place_ball(pose.position());
        break;
      case ControlKind::kPause:
        world->set_paused(true);
        break;
      case ControlKind::kResume:
        world->set_paused(false);
        break;
      case ControlKind::kSetActive:
        if (valid_robot) world->set_active(c.robot_id, c.active);
        break;
      case ControlKind::kEnd:
        state->ended = true;
        break;
      case ControlKind::kTickDone:
        state->game_revision = c.game_revision;
        break;
    }
  }
}

std::array<RobotCommand, kMaxRobots> robot_commands(const TickInputs& inputs,
                                                    std::vector<std::pair<int, std::string>>* refused) {
  std::array<RobotCommand, kMaxRobots> out{};
  for (int id = 0; id < kMaxRobots; ++id) {
    if (!inputs.commands[id]) continue;
    std::string why;
    if (auto rc = to_robot_command(*inputs.commands[id], &why)) {
      out[id] = *rc;
    } else if (refused != nullptr) {
      refused->emplace_back(id, why);
    }
  }
  return out;
}

void apply_tick(const TickInputs& inputs, World* world, LoopState* state,
                std::vector<std::pair<int, std::string>>* refused) {
  state->presence = inputs.presence;
  apply_controls(inputs.controls, world, state);
  if (inputs.tick < 0 || state->ended) return;
  world->step(robot_commands(inputs, refused));
}

Presence next_presence(const Presence& before, const std::array<bool, kMaxRobots>& got, int robots) {
  Presence p = before;
  for (int id = 0; id < kMaxRobots; ++id) {
    if (id >= robots) {
      p.answered[id] = false;
      continue;
    }
    p.answered[id] = got[id];
    p.misses[id] = got[id] ? 0 : before.misses[id] + 1;
    p.absent[id] = p.misses[id] >= static_cast<uint32_t>(kAbsentAfterMisses);
  }
  return p;
}

}  // namespace legged::worldsim
