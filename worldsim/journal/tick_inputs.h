// The inputs the world consumes in one lockstep tick, as plain values, and
// the one function that applies them to a World: the live DDS loop
// (worldsim/app/world_node.cpp) and the journal's replay
// (worldsim/journal/world_journal.h) both call apply_tick(), so a replayed
// world makes exactly the calls the live one made (DESIGN section 11,
// durability by replay). No DDS here: the adapter converts its samples to
// these types (worldsim/app/msg_convert.h).
//
// Which tick a TickInputs stands for (docs/architecture.md, the lockstep):
// TickInputs{tick = t} holds what the world took in between publishing the
// outputs of tick t (WorldTruth(t), every SensorFrame(t)) and publishing
// those of t+1:
//   - the robots' ActuatorCommand(t) that arrived within the tick's wait
//     (commands[id] set: the robot answered; unset: it stands still);
//   - the referee's WorldControls from the first one not yet applied
//     through its TICK_DONE(t) (or its END), in seq order;
//   - the answered/absent/miss bookkeeping after collecting tick t (what
//     WorldTruth(t+1) reports and which robots tick t+1 waits for).
// apply_tick() applies the controls in order, then, unless they ended the
// match, steps the world from t to t+1 with the commands. tick = -1 is the
// prelude: the controls through TICK_DONE(-1), applied before tick 0, no
// commands, no step.
//
// Units: SI (metres, radians, seconds), the wire's own floats kept as floats
// so a journaled command converts to the bit-identical RobotCommand.
// Thread-safety: plain values and free functions; a World is used by one
// thread at a time.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/core/robot_id.h"
#include "worldsim/physics/world.h"

namespace legged::worldsim {

// A robot is not waited for once it has missed this many ticks in a row
// (a dead or SIGSTOPped robot costs the world one tick timeout, then play
// goes on without it); it is waited for again from its first
// answer.
constexpr int kAbsentAfterMisses = 1;

// The part of an ActuatorCommand the world acts on: every value
// to_robot_command() reads, exactly as it came off the wire.
struct WireCommand {
  std::array<std::array<float, 12>, kSubstepsPerTick> leg_rad{};  // frames[k].leg_rad
  uint8_t walk_type = 0;                                          // walk.walk_type
  float forward_m_per_step = 0.0f;                                // walk.*
  float left_m_per_step = 0.0f;
  float turn_ccw_rad_per_step = 0.0f;
  float step_period_s = 0.0f;
  float head_tilt_rad = 0.0f;  // frames[4] (the tick's last effector frame)
  float head_pan_rad = 0.0f;
  float mouth_rad = 0.0f;
};

// The body command a wire command asks for, or the reason it is refused (a
// non-finite value, a step period outside 0..10 s): the robot then stands
// still for the tick.
std::optional<RobotCommand> to_robot_command(const WireCommand& wire, std::string* why_refused);

// The kinds of msg::ControlType, by the same numbers (msg_convert.cpp
// checks them against the IDL at compile time).
enum class ControlKind : uint8_t {
  kPlaceRobot = 0,
  kPlaceBall = 1,
  kPause = 2,
  kResume = 3,
  kSetActive = 4,
  kEnd = 5,
  kTickDone = 6,
};

// One WorldControl of the referee, every field of the sample.
struct ControlInput {
  uint32_t seq = 0;
  int32_t tick = 0;  // the tick the referee decided it at
  ControlKind kind = ControlKind::kTickDone;
  uint16_t robot_id = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  bool active = false;
  uint32_t game_revision = 0;  // kTickDone: the GameState revision in force
};

// Which robots the world waits for and what WorldTruth reports of them.
struct Presence {
  std::array<bool, kMaxRobots> answered{{true, true, true, true, true, true}};  // last tick's command came
  std::array<bool, kMaxRobots> absent{};      // not waited for until it answers again
  std::array<uint32_t, kMaxRobots> misses{};  // unanswered ticks in a row
};

// The world loop's own state besides the World: what WorldTruth and the
// SensorFrames carry, and whether the referee has ended the match.
struct LoopState {
  uint32_t controls_applied = 0;  // highest WorldControl seq applied
  uint32_t game_revision = 0;     // from the last TICK_DONE applied
  bool ended = false;             // a CONTROL_END was applied
  Presence presence;
};

struct TickInputs {
  int64_t tick = -1;
  std::array<std::optional<WireCommand>, kMaxRobots> commands{};  // set: answered within the wait
  std::vector<ControlInput> controls;                              // in seq order
  Presence presence;  // after collecting this tick's commands
};

// Applies controls in order to `world`: places robots and the ball, pauses,
// resumes, (de)activates robots; records seq, game revision and END in
// `state`. An out-of-range robot id is ignored, as on the wire.
void apply_controls(const std::vector<ControlInput>& controls, World* world, LoopState* state);

// What the robots' commands of `inputs` ask of their bodies (a refused or
// missing command: RobotCommand{}, standing still). Each refusal is added
// to `refused` (wire id, reason) when it is not null.
std::array<RobotCommand, kMaxRobots> robot_commands(const TickInputs& inputs,
                                                    std::vector<std::pair<int, std::string>>* refused = nullptr);

// The tick as the live loop does it: state->presence = inputs.presence,
// apply_controls(inputs.controls), then, if tick >= 0 and the match has not
// ended, world->step(robot_commands(inputs)).
void apply_tick(const TickInputs& inputs, World* world, LoopState* state,
                std::vector<std::pair<int, std::string>>* refused = nullptr);

// The bookkeeping after collecting one tick: got[id] says robot id's
// command arrived in time. Robots >= robots are never answered.
Presence next_presence(const Presence& before, const std::array<bool, kMaxRobots>& got, int robots);

}  // namespace legged::worldsim
