// A scenario test (`legged scenario`, docs/scenarios.md): a match set-up,
// an optional initial placement, and a timeline of steps, each a trigger,
// actions, and assertions. Pure data; scenario_parse.h reads it from YAML,
// scenario_timeline.h runs it.
//
// Units: metres, radians, simulated seconds (converted to 40 ms ticks
// where the timeline needs them). Every element remembers the line of the
// scenario file it came from, so a failure names it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/core/game_state.h"
#include "common/core/referee_event_type.h"
#include "common/core/robot_id.h"
#include "common/field/field_model.h"

namespace legged::launch::scenario {

// An event pattern: every field set must match (type is required).
struct EventMatcher {
  RefereeEventType type = RefereeEventType::kKickoff;  // written by its name: goal, penalized, applied, ...
  std::optional<TeamColour> team;    // the team named by the event's detail or its robots
  std::optional<RobotId> robot;      // among the event's robots
  std::string detail_contains;       // substring of the detail
  std::string command_id;            // the id of the command it answers
};

// A half-open interval [lo, hi] of metres.
struct Span {
  double lo_m = 0.0;
  double hi_m = 0.0;
};

// Something that is true or false at one tick of a running match.
enum class ConditionKind {
  kScore,          // score == {red, blue}
  kState,          // play state
  kHalf,           // half == n
  kPaused,         // paused == flag
  kKickoff,        // kickoff team
  kAttacksYellow,  // team attacks the yellow goal (+x)
  kPenalized,      // robot penalised == flag
  kBallIn,         // ball within the box x, y
  kBallInGoal,     // ball inside a goal (or in none)
  kRobotIn,        // robot within the box x, y
  kRobotAt,        // robot within within_m of (x, y)
  kDistance,       // distance between robot and robot-or-ball below/above a bound
  kPoseError,      // |belief - truth| of a robot's pose below a bound (RobotStatus)
  kEvent,          // an event matching `event` since the step began (or the scenario's start)
  kNoEvent,        // no event matching `event` since then
  kAnswer,         // the referee's answer to command `event.command_id`: applied flag, detail
  kClock,          // the half's remaining game time below/above bounds (below_m/above_m hold seconds)
};

struct Condition {
  ConditionKind kind = ConditionKind::kState;
  int line = 0;
  int score[2] = {0, 0};
  PlayState state = PlayState::kInitial;
  int half = 1;
  bool flag = true;          // kPaused, kPenalized, kAnswer (applied)
  TeamColour team = TeamColour::kRed;
  RobotId robot;
  std::optional<RobotId> other;  // kDistance: the second robot; none is the ball
  Span x, y;                     // kBallIn, kRobotIn
  double x_m = 0.0, y_m = 0.0, within_m = 0.0;  // kRobotAt
  std::optional<double> below_m, above_m;       // kDistance, kPoseError (below_m); kClock: seconds
  std::optional<GoalColour> goal;  // kBallInGoal: nullopt is "in no goal"
  EventMatcher event;            // kEvent, kNoEvent, kAnswer
  bool since_start = false;      // kEvent, kNoEvent: count from tick 0, not the step
};

enum class ActionKind {
  kRef,    // any `legged ref` command: verb and args
  kKill,   // SIGKILL a named process (the supervisor restarts it as its policy says)
  kStop,   // SIGSTOP a named process for stop_ms wall milliseconds
};

struct Action {
  ActionKind kind = ActionKind::kRef;
  int line = 0;
  std::string verb;               // kRef
  std::vector<std::string> args;  // kRef
  std::string reason;             // kRef
  std::string id;                 // kRef: the command id (default: derived from the file and line)
  std::string process;            // kKill, kStop: fault_schedule.h's names
  int stop_ms = 0;                // kStop
};

enum class TriggerKind {
  kNow,         // the tick the previous step ended
  kAtTick,      // at a tick of the match
  kAfterTicks,  // n ticks after the previous step ended
  kWhen,        // the first tick at which every condition holds
};

struct Step {
  std::string name;
  int line = 0;
  TriggerKind trigger = TriggerKind::kNow;
  int64_t ticks = 0;                // kAtTick, kAfterTicks
  std::vector<Condition> when;      // kWhen
  int64_t timeout_ticks = 0;        // kWhen: fail this long after the step began
  std::vector<Condition> expect;    // checked at the trigger tick
  std::vector<Action> actions;      // sent at the trigger tick, applied from the next
  std::vector<EventMatcher> never;  // none of these events during the span ...
  int64_t span_ticks = 0;           // ... of this many ticks after the trigger
};

struct MatchSetup {
  std::string home = "unsw";
  std::string away = "cmu";
  double half_s = 20.0;
  uint64_t seed = 1;
  std::string camera = "blobs";
  std::string legs = "on";
  std::string teamcomm = "on";
  std::string restart = "on-failure";
  bool manual = false;
  bool in_process = false;  // the lockstep engine in this process (no kill, restart or stop)
};

enum class EndKind {
  kFinish,   // after the last step the scenario ends the match (`state finished`)
  kWhistle,  // the match plays on to its final whistle
};

struct Scenario {
  std::string file;
  std::string name;
  std::string description;
  MatchSetup match;
  std::vector<Action> place;  // applied at tick 0, after the kick-off placement
  std::vector<Step> steps;
  EndKind end = EndKind::kFinish;
  double wall_timeout_s = 120.0;  // the whole scenario, in wall seconds: never a hang
};

// Ticks of 40 ms nearest to `s` simulated seconds (at least 0).
int64_t ticks_of_s(double s);

}  // namespace legged::launch::scenario
