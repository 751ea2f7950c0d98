// One whole match in one process: the lockstep of worldsim, the referee and
// the six robots, tick for tick as the eight processes play it over DDS
// (docs/architecture.md, one engine), so that for the same definition the
// result (score, events, truth hash) is the DDS match's.
//
// Each tick t runs the processes' own parts of the tick function, with the
// same samples between them as the wire carries:
//   world:   WorldTruth(t) (fill_world_truth) and every SensorFrame(t)
//            (SensorFrameRenderer), naming the GameState revision of the
//            last TICK_DONE applied;
//   referee: RefereeTick::rule() and publish() on WorldTruth(t): the
//            controls through TICK_DONE(t), a GameState when it changed;
//   robots:  run_robot_tick() on SensorFrame(t) with the GameState of the
//            revision it names and the teammates' reports made before t;
//            the reports due at t go, as TeamMessages, to the teammates'
//            mailboxes (teamcomm/team_mailbox.h) for later ticks;
//   world:   apply_tick() with the robots' ActuatorCommand(t) as wire
//            values and the referee's controls (worldsim/journal/tick_inputs.h).
// Every robot answers every tick here, as every robot of an undisturbed DDS
// match does. Operator orders come from an OrderSource (a scenario's
// actions, applied at the tick a gated referee would apply them); faults
// are the processes' business: an in-process match has none.
//
// Observers: after each tick's robot cycles and before the world steps, the
// observer (if any) gets a TickView: the world, the referee's step and each
// robot's inputs and outputs of that tick.
//
// Ownership: InProcessMatch owns everything it runs; the definition is
// copied. Not thread-safe: one thread runs a match.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>

#include "common/config/robot_model.h"
#include "robot/core/team_config.h"
#include "common/core/status.h"
#include "common/field/field_model.h"
#include "referee/rules/referee_core.h"
#include "robot/core/robot_brain.h"
#include "robot/perception/robots/robot_distance.h"
#include "robot/vision/colour_table.h"
#include "worldsim/camera/camera_mode.h"
#include "worldsim/camera/image_camera.h"
#include "world.h"
#include "worldsim/physics/world.h"

namespace legged::engine {

// What a match is: everything the eight processes would be started with.
struct MatchDef {
  FieldModel field;
  RobotModel robot;
  referee::RulesDef rules;                  // half_s and auto_start as the referee would run them
  std::string home = "unsw";         // team config names (red, blue), as in the result
  std::string away = "cmu";
  std::array<TeamConfig, 2> teams;   // red (home), blue (away)
  std::array<bool, 2> teamcomm{{true, true}};  // red, blue: robot --teamcomm on
  uint64_t seed = 1;
  worldsim::CameraMode camera = worldsim::CameraMode::kImage;
  worldsim::ImageCameraDef image_camera;
  bool legs = true;                  // PhysicsDef::legs_move_bodies (worldsim --legs)
  std::shared_ptr<const robot::vision::ColourTable> colour_table;  // every robot's, as the robot process loads it
  // Every robot's distance curve, as the robot process loads it
  // (load_robot_distance, robot/perception/robots/robot_distance_file.h).
  // Required: the default is a placeholder, not the robots' curve.
  robot::RobotDistanceFit robot_distance;
  std::string result_path;           // the referee's result JSON (match_record.h); empty: none
  std::string log_path;              // the referee's match log (.jsonl or .mcap: match_record.h); empty: none
};

// One tick as the observer sees it; valid during the callback only.
struct TickView {
  int64_t tick = 0;
  const worldsim::World* world = nullptr;    // before it steps to tick + 1
  const referee::RefereeStep* step = nullptr;  // the referee's decision on WorldTruth(tick)
  const referee::RefereeCore* referee = nullptr;  // after that decision
  std::array<const robot::RobotInputs*, kMaxRobots> inputs{};
  std::array<const robot::RobotOutputs*, kMaxRobots> outputs{};
  std::array<const robot::RobotBrain*, kMaxRobots> brains{};
};
using TickObserver = std::function<void(const TickView&)>;

// Tick t before the referee decides it: the match as the referee left it
// after t - 1 (its core: GameState, events, answers), WorldTruth(t), and
// the robots' outputs of t (their cycle of t does not depend on the
// referee's decision of t). Valid during the callback only.
struct OrderView {
  int64_t tick = 0;
  const referee::RefereeCore* referee = nullptr;
  const GameState* game = nullptr;  // as published with TICK_DONE(t - 1): revision, clock and all
  const worldsim::World* world = nullptr;
  const legged::msg::WorldTruth* truth = nullptr;
  std::array<const robot::RobotOutputs*, kMaxRobots> outputs{};
};
// The operator orders the referee applies at tick t (as a RefereeCommand
// taken with WorldTruth(t) over DDS): a scenario's actions.
using OrderSource = std::function<std::vector<referee::RefereeOrder>(const OrderView&)>;

struct MatchSummary {
  int64_t ticks = 0;
  std::array<int, 2> score{};
  uint64_t truth_hash = 0;
  bool finished = false;
  // Per receiving robot (wire id): teammates' reports its mailbox refused.
  std::array<int64_t, kMaxRobots> refused_reports{};
};

class InProcessMatch {
 public:
  explicit InProcessMatch(MatchDef def);
  ~InProcessMatch();
  InProcessMatch(const InProcessMatch&) = delete;
  InProcessMatch& operator=(const InProcessMatch&) = delete;

  // Plays the match to its end (the referee's END); writes the result and
  // log when the definition names them. An error only for an unwritable
  // result or log.
  Expected<MatchSummary> run(const TickObserver& observer = nullptr, const OrderSource& orders = nullptr);

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace legged::engine
