// The referee's game logic for the foundation: INITIAL -> READY -> SET ->
// PLAYING, goal -> kick-off, half time, second half, FINISHED; robots placed
// at kick-off positions through world controls; goals counted from truth.
//
// REQUIRES: RulesDef (configs/rules/*.yaml), the field, the two team names
//           (home plays red, away blue), and each tick the TruthView of
//           WorldTruth(t).
// PROVIDES: for each tick the GameState(t), the WorldControl requests to
//           send with it, and the events decided at t (tick, type, robots).
//
// Pure and deterministic: no DDS, no wall clock. The game clock runs only
// in PLAYING and counts ticks of 40 ms.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/core/game_state.h"
#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "common/core/status.h"
#include "common/field/field_model.h"

namespace legged::referee {

struct RulesDef {
  double half_s = 600.0;            // playing time per half
  double ready_s = 2.0;             // READY: robots placed, walk to positions
  double set_s = 1.0;               // SET: robots stand still
  double half_time_s = 0.0;         // break between halves (simulated)
  double goal_celebration_s = 1.0;  // PLAYING clock stops this long after a goal, before READY
  int inactive_after_ticks = 25;    // missed answers in a row before a robot is inactive
  bool switch_ends_at_half = true;

  // configs/rules/<name>.yaml; errors name the file, line and key.
  static Expected<RulesDef> load(const std::string& path);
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
  std::string type;              // kickoff, goal, half_time, second_half, finished, robot_inactive, robot_active
  std::string detail;            // human-readable
  std::vector<int> robots;       // wire ids involved
  std::optional<TeamColour> team;
};

struct RefereeStep {
  GameState state;                        // GameState(t)
  std::vector<ControlRequest> controls;   // to send before GameState(t)
  std::vector<GameEvent> events;          // decided at t
};

class RefereeCore {
 public:
  RefereeCore(const RulesDef& rules, const FieldModel& field, std::string home_team, std::string away_team);

  RefereeStep step(const TruthView& truth);

  const GameState& state() const { return state_; }
  bool finished() const { return state_.state == PlayState::kFinished; }
  const std::vector<GameEvent>& events() const { return events_; }
  // Ticks of PLAYING so far.
  int64_t playing_ticks() const { return playing_ticks_; }

 private:
  RulesDef rules_;
  const FieldModel& field_;
  GameState state_;
  std::vector<GameEvent> events_;
  int64_t playing_ticks_ = 0;
  double state_elapsed_s_ = 0.0;
  std::array<int, kMaxRobots> missed_{};
};


}  // namespace legged::referee
