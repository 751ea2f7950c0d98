// The referee's game logic: INITIAL -> READY -> SET -> PLAYING, goals and
// kick-offs, half time, the second half, FINISHED; fouls and stoppages;
// operator orders. The full specification (timing, revisions, fouls,
// orders) is docs/referee.md, "The referee core".
//
// REQUIRES: RulesDef (configs/rules/*.yaml), the field, the two team names
//           (home plays red, away blue); each tick the TruthView of
//           WorldTruth(t) and the operator orders taken with it.
// PROVIDES: per tick a RefereeStep: GameState(t), the WorldControl requests
//           to send with it, the events decided at t, one OrderAnswer per
//           order.
//
// Units: SI; durations are rounded to whole ticks (n = round(s / kTickS)).
// Pure and deterministic: no DDS, no wall clock. Not thread-safe: one
// RefereeCore per match, stepped by one thread.
#pragma once

#include <array>
#include <map>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/core/game_state.h"
#include "common/core/referee_event_type.h"
#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "common/core/status.h"
#include "common/core/timing.h"
#include "common/field/field_model.h"

namespace legged::referee {

// One tick of simulated time (DESIGN section 4).

// Whole ticks nearest to a duration (negative durations give 0).
int64_t ticks_for_s(double duration_s);

struct RulesDef {
  double half_s = 600.0;            // playing time per half
  double ready_s = 2.0;             // READY: robots placed, walk to positions
  double set_s = 1.0;               // SET: robots stand still
  double half_time_s = 0.0;         // break between halves (simulated)
  double goal_celebration_s = 1.0;  // PLAYING clock stops this long after a goal, before READY
  int inactive_after_ticks = 25;    // missed answers in a row before a robot is inactive
  bool switch_ends_at_half = true;
  // Leave INITIAL on the first step; false waits for start() (operator mode).
  bool auto_start = true;
  // Fouls and stoppages (see the top of this file); a zero time disables.
  double stuck_ball_s = 10.0;           // no progress this long: drop ball
  double stuck_ball_progress_m = 0.10;  // moving less than this is no progress
  double penalty_s = 30.0;              // a penalised robot stays out this long
  bool illegal_defender = true;         // penalise a second defender in its own region
  double locked_s = 3.0;                // locked together this long: separate
  double locked_distance_m = 0.30;      // centres closer than this ...
  double locked_move_m = 0.05;          // ... each moving less than this
  double separate_m = 0.20;             // each robot moved this far from the midpoint

  // configs/rules/<name>.yaml; errors name the file, line and key. Unknown
  // keys, half_s that is not at least one tick, negative durations and
  // inactive_after_ticks < 1 are errors. Keys absent keep the defaults above,
  // except half_s, which is required.
  static Expected<RulesDef> load(const std::string& path);
  // The same from YAML text; `name` stands in for the file name in errors.
  static Expected<RulesDef> parse(const std::string& text, const std::string& name);
};

struct RobotTruthView {
  Pose2D pose;
  bool active = true;
  bool answered = true;
};

struct TruthView {
  int64_t tick = 0;
  Vec2 ball_m;
  std::optional<GoalColour> ball_in_goal;
  std::array<RobotTruthView, kMaxRobots> robots;
  uint64_t state_hash = 0;
};

enum class ControlKind { kPlaceRobot, kPlaceBall, kPause, kResume, kSetActive, kEnd };

struct ControlRequest {
  ControlKind kind = ControlKind::kPlaceBall;
  int robot_wire_id = 0;
  Pose2D pose;
  bool active = true;
};

struct GameEvent {
  int64_t tick = 0;
  // One of the referee's own decisions (common/core/referee_event_type.h:
  // kKickoff ... kPlaced; never kApplied, kRejected or kHeld).
  RefereeEventType type = RefereeEventType::kKickoff;
  std::string detail;       // human-readable
  std::vector<int> robots;  // wire ids involved
  std::optional<TeamColour> team;
};

// An operator's command (RefereeCommand). Verbs and args:
//   pause | resume | status | dropball
//   goal <team> | kickoff <team>
//   penalize <team> <player> (reason in `reason`) | unpenalize <team> <player>
//   state <initial|ready|set|playing|finished>
//   place ball <x_m> <y_m> | place <team> <player> <x_m> <y_m> <heading_rad>
//   (one kPlaceBall / kPlaceRobot control and a "placed" event; the point
//   must lie within the field's walls, |x| <= length/2, |y| <= width/2; a
//   penalised or lost robot cannot be placed; illegal once FINISHED; legal
//   in every other state, paused too; a placed ball restarts the stuck-ball
//   count)
//   robot_lost <team> <player> (the launcher's report that the robot's
//   process died; `reason` says how, e.g. "killed by signal 9 (SIGKILL)")
// <team> is red, blue, or a team's config name; <player> is 1..3.
struct RefereeOrder {
  std::string command_id;
  std::string verb;
  std::vector<std::string> args;
  std::string reason;
};

struct OrderAnswer {
  std::string command_id;
  std::string verb;
  int64_t tick = 0;         // the step it was decided at
  bool applied = false;
  std::string detail;       // what was done, or why it was rejected
  std::vector<int> robots;  // wire ids involved
};

struct RefereeStep {
  GameState state;                       // GameState(t)
  std::vector<ControlRequest> controls;  // to send before GameState(t)
  std::vector<GameEvent> events;         // decided at t
  std::vector<OrderAnswer> answers;      // one per order passed to step(), in order
};

// The five neutral spots a stuck ball is dropped on (not in the seed's
// text; assumed): the centre spot and the points halfway from the centre
// to each corner, (+-length/4, +-width/4).
std::vector<Vec2> neutral_spots(const FieldModel& field);
// The neutral spot nearest to p (ties: the first in neutral_spots order).
Vec2 nearest_neutral_spot(const FieldModel& field, const Vec2& p);
// Where a robot returns after a penalty: on the halfway line by the +y
// sideline, in its own half, facing into the field; players spaced apart.
Pose2D return_pose(const FieldModel& field, RobotId id, bool attacks_yellow);

class RefereeCore {
 public:
  // Copies the rules and the field. Team 0 (red) is home_team, team 1 (blue)
  // away_team; red attacks yellow and kicks off in the first half.
  RefereeCore(const RulesDef& rules, const FieldModel& field, std::string home_team, std::string away_team);

  // Call exactly once per tick, with increasing ticks. After FINISHED the
  // state only follows the tick and no controls or events are produced.
  RefereeStep step(const TruthView& truth);
  // The same, applying `orders` after the tick's automatic progression.
  RefereeStep step(const TruthView& truth, const std::vector<RefereeOrder>& orders);

  // Asks to leave INITIAL at the next step (when auto_start is false).
  // No effect in any other state.
  void start() { start_requested_ = true; }

  const GameState& state() const { return state_; }
  bool finished() const { return state_.state == PlayState::kFinished; }
  const std::vector<GameEvent>& events() const { return events_; }
  // Every answer given (duplicates of an id are not repeated here).
  const std::vector<OrderAnswer>& answers() const { return answers_; }
  // Ticks of PLAYING so far with the clock running.
  int64_t playing_ticks() const { return playing_ticks_; }
  // Number of step() calls so far.
  int64_t ticks_stepped() const { return ticks_stepped_; }
  // Whether the game clock runs in the current state (PLAYING, no goal
  // celebration).
  bool clock_running() const { return phase_ == Phase::kPlaying && !state_.paused; }
  const RulesDef& rules() const { return rules_; }

 private:
  // Finer than PlayState: the goal celebration shows PLAYING, the half-time
  // break shows INITIAL.
  enum class Phase { kInitial, kReady, kSet, kPlaying, kGoalCelebration, kHalfTimeBreak, kFinished };

  void enter(Phase phase, RefereeStep* out);
  void enter_ready(RefereeStep* out);
  void end_half(RefereeStep* out);
  void track_answers(const TruthView& truth, RefereeStep* out);
  void emit(RefereeStep* out, RefereeEventType type, std::string detail, std::vector<int> robots,
            std::optional<TeamColour> team);
  void control(RefereeStep* out, ControlRequest request);

  // Fouls (referee_fouls.cpp), run on each played tick.
  void run_fouls(const TruthView& truth, RefereeStep* out);
  void check_stuck_ball(const TruthView& truth, RefereeStep* out);
  void check_defenders(const TruthView& truth, RefereeStep* out);
  void check_locked(const TruthView& truth, RefereeStep* out);
  void count_down_penalties(RefereeStep* out);
  void penalize(int wire, const std::string& reason, RefereeStep* out);
  void lose(int wire, const std::string& reason, RefereeStep* out);
  void put_back(int wire, RefereeStep* out);           // on the field at return_pose()
  void set_on_field(int wire, bool on_field, RefereeStep* out);  // one kSetActive control
  void unpenalize(int wire, const std::string& why, RefereeStep* out);
  void reset_fouls();
  void drop_ball(const Vec2& from, const std::string& why, RefereeStep* out);
  bool penalized(int wire) const;

  // Orders (referee_orders.cpp).
  OrderAnswer apply(const RefereeOrder& order, RefereeStep* out);
  OrderAnswer apply_state(const std::string& target, RefereeStep* out);
  OrderAnswer apply_place(const RefereeOrder& order, RefereeStep* out);  // referee_place.cpp
  // "red"/"blue"/a team name and "1".."3" to a wire id; empty, or why not.
  std::string resolve_robot(const std::string& team, const std::string& player, int* wire) const;
  void score(TeamColour scorer, const std::string& how, RefereeStep* out);
  void finish(RefereeStep* out);

  std::vector<OrderAnswer> answers_;
  std::map<std::string, size_t> answered_ids_;  // command id -> index in answers_
  Vec2 ball_m_;                                 // ball of the tick being decided

  // Foul state.
  Vec2 ball_anchor_m_;
  int64_t ball_still_ticks_ = 0;
  std::array<int64_t, kMaxRobots> penalty_ticks_left_{};
  std::array<int64_t, kMaxRobots> region_entry_tick_{};  // -1: outside its own penalty region
  struct LockTrack {
    int64_t ticks = 0;  // 0: not locked
    Vec2 anchor_a, anchor_b;
  };
  std::array<LockTrack, 9> locks_{};  // red player i x blue player j: i * 3 + j
  bool fouls_primed_ = false;        // anchors hold positions from a played tick

  RulesDef rules_;
  FieldModel field_;
  GameState state_;
  std::vector<GameEvent> events_;
  Phase phase_ = Phase::kInitial;
  int64_t playing_ticks_ = 0;
  int64_t ticks_stepped_ = 0;
  int64_t phase_ticks_ = 0;  // steps shown in the current phase so far
  int64_t half_remaining_ticks_ = 0;
  TeamColour first_half_kickoff_ = TeamColour::kRed;
  bool start_requested_ = false;
  bool end_sent_ = false;
  int64_t tick_ = 0;  // tick of the step being decided
  std::array<int, kMaxRobots> missed_{};
  std::array<bool, kMaxRobots> lost_{};            // robot_lost applied, not yet answering again
  std::array<int64_t, kMaxRobots> lost_at_tick_{};  // the step the loss was applied at

  // Durations in ticks, from rules_.
  int64_t ready_ticks_ = 0;
  int64_t set_ticks_ = 0;
  int64_t half_ticks_ = 0;
  int64_t half_time_ticks_ = 0;
  int64_t celebration_ticks_ = 0;
  int64_t stuck_ball_ticks_ = 0;
  int64_t penalty_ticks_ = 0;
  int64_t locked_ticks_ = 0;
};

}  // namespace legged::referee
