#include "engine/session.h"

#include <optional>
#include <string>
#include <utility>

#include "common/dds/game_msg.h"
#include "actuator.h"
#include "engine/robot_cycle.h"
#include "robot/app/robot_msg.h"
#include "robot/behaviour/behaviour.h"
#include "sensor.h"
#include "worldsim/app/msg_convert.h"
#include "worldsim/app/sensor_frames.h"
#include "worldsim/camera/world_scene.h"

namespace legged::engine {

namespace msg = legged::msg;

struct Session::State {
  explicit State(SessionDef d) : def(std::move(d)), world(def.world), renderer(world, def.camera, def.image_camera) {
    for (int w = 0; w < kMaxRobots; ++w) world.set_active(w, false);
    for (const SessionRobotDef& r : def.robots) {
      const int w = static_cast<int>(r.id.wire());
      brains[w] = r.behaviour ? std::make_unique<robot::RobotBrain>(r.id, r.team, def.world.robot, def.world.field,
                                                                    def.robot_distance, def.world.seed, r.behaviour())
                              : std::make_unique<robot::RobotBrain>(r.id, r.team, def.world.robot, def.world.field,
                                                                    def.robot_distance, def.world.seed);
      if (def.colour_table) brains[w]->set_colour_table(def.colour_table);
      if (r.start_unplaced) brains[w]->start_unplaced();
      world.set_active(w, true);
      world.place_robot(w, r.pose);
    }
    for (const ScriptedRobotDef& r : def.scripted) {
      const int w = static_cast<int>(r.id.wire());
      scripts[w] = r.script;
      world.set_active(w, true);
      world.place_robot(w, r.pose);
    }
    for (const StandingBodyDef& b : def.standing) {
      world.set_active(static_cast<int>(b.id.wire()), true);
      world.place_robot(static_cast<int>(b.id.wire()), b.pose);
    }
    world.place_ball(def.ball_m);
  }

  SessionDef def;
  worldsim::World world;
  worldsim::SensorFrameRenderer renderer;
  worldsim::LoopState loop;
  std::array<std::unique_ptr<robot::RobotBrain>, kMaxRobots> brains;
  std::array<std::function<robot::RobotOutputs(const robot::RobotInputs&, int64_t)>, kMaxRobots> scripts;
  std::array<std::optional<robot::RobotTickResult>, kMaxRobots> cycles;
};

Session::Session(SessionDef def) : s_(std::make_unique<State>(std::move(def))) {}
Session::~Session() = default;

Status Session::step(const GameOf& game_of) {
  State& s = *s_;
  const int64_t t = s.world.tick();
  const worldsim::Scene scene = worldsim::scene_of(s.world);
  worldsim::TickInputs inputs;
  inputs.tick = t;
  std::array<bool, kMaxRobots> got{};
  msg::SensorFrame frame;
  for (int w = 0; w < kMaxRobots; ++w) {
    if (!s.brains[w] && !s.scripts[w]) continue;
    const RobotId id = *RobotId::from_wire(static_cast<uint32_t>(w));
    s.renderer.fill(scene, w, 0, &frame);
    if (s.scripts[w]) {
      robot::RobotTickResult cycle;
      std::string why;
      if (!robot::from_sensor_frame(frame, &cycle.inputs, &why)) {
        return Status::Error("session: tick " + std::to_string(t) + ": SensorFrame of " + id.name() + " refused: " + why);
      }
      cycle.outputs = s.scripts[w](cycle.inputs, t);
      msg::ActuatorCommand sample;
      robot::to_actuator_command(id, t, cycle.outputs, &sample);
      inputs.commands[w] = worldsim::wire_command_of(sample);
      s.cycles[w] = std::move(cycle);
      got[w] = true;
      continue;
    }
    // The GameState as the robot gets it: through the wire's sample.
    msg::GameState game_msg;
    to_msg(game_of(id, t), &game_msg);
    GameState game;
    if (!from_msg(game_msg, &game)) {
      return Status::Error("session: tick " + std::to_string(t) + ": the GameState for " + id.name() + " is malformed");
    }
    robot::RobotTickResult cycle;
    if (Status st = cycle_robot(id, *s.brains[w], frame, game, {}, &cycle, &inputs.commands[w]); !st.ok()) {
      return Status::Error("session: tick " + std::to_string(t) + ": " + st.message());
    }
    s.cycles[w] = std::move(cycle);
    got[w] = true;
  }
  inputs.presence = worldsim::next_presence(s.loop.presence, got, kMaxRobots);
  std::vector<std::pair<int, std::string>> refused;
  worldsim::apply_tick(inputs, &s.world, &s.loop, &refused);
  if (!refused.empty()) {
    return Status::Error("session: tick " + std::to_string(t) + ": command of " +
                         RobotId::from_wire(static_cast<uint32_t>(refused[0].first))->name() + " refused: " +
                         refused[0].second);
  }
  return Status::Ok();
}

worldsim::World& Session::world() { return s_->world; }
const worldsim::World& Session::world() const { return s_->world; }

const robot::RobotInputs* Session::inputs(int wire_id) const {
  const auto& c = s_->cycles[static_cast<size_t>(wire_id)];
  return c ? &c->inputs : nullptr;
}

const robot::RobotOutputs* Session::outputs(int wire_id) const {
  const auto& c = s_->cycles[static_cast<size_t>(wire_id)];
  return c ? &c->outputs : nullptr;
}

robot::RobotBrain* Session::brain(int wire_id) { return s_->brains[static_cast<size_t>(wire_id)].get(); }

}  // namespace legged::engine
