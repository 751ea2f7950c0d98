// The match harness behind `legged match-eval`: whole matches of the real
// system played by the one lockstep engine (engine/in_process_match.h), the
// blob camera and bodies moved by their legs: for the same seed and configs
// each match is the one `legged match --camera blobs` plays over DDS, and
// this harness only observes it (a TickView per tick).
//
// Team messages go through each robot's teamcomm::TeamMailbox as over the
// wire (a report made at tick t is delivered from t+1); teamcomm off for a
// side: its robots get no teammates' reports.
//
// REQUIRES: MatchEvalSetup (field, robot model, rules, the two team
//           configs, teamcomm per side, the match seed, half length).
// PROVIDES: MatchOutcome: goals per side, ticks played, possession (the
//           share of clock-running ticks in which the robot nearest the
//           ball at the start of the tick, within kPossessionRangeM, was of
//           that side; ticks with
//           nobody that close count for neither), kicks, penalties and
//           refused teammates' reports per side, goals per half, the
//           robot-ticks the ball was in view but not recognised, the ticks
//           of each skill;
//           every referee event to the `events` callback when given.
// Deterministic: the same setup (seed included) gives the same outcome.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "common/config/robot_model.h"
#include "robot/core/team_config.h"
#include "common/core/status.h"
#include "common/field/field_model.h"
#include "referee/rules/referee_core.h"
#include "robot/perception/robots/robot_distance.h"

namespace legged::launch::eval {

constexpr double kPossessionRangeM = 0.35;

struct MatchEvalSetup {
  FieldModel field;
  RobotModel robot;
  robot::RobotDistanceFit robot_distance;  // the robots' loaded curve (robot_distance_file.h)
  referee::RulesDef rules;
  TeamConfig home;  // red
  TeamConfig away;  // blue
  bool teamcomm_home = true;
  bool teamcomm_away = true;
  uint64_t seed = 1;
};

// What one side did in a match.
struct SideOutcome {
  int goals = 0;
  double possession = 0.0;  // 0..1
  int kicks = 0;            // kicks that launched the ball (worldsim RobotState::kicks)
  // Robots of the side penalised by the referee ("penalized" events), and
  // teammates' reports the side's mailboxes refused (teamcomm on only).
  int penalties = 0;
  int refused_reports = 0;
  // Goals scored in the first [0] and second [1] half. The sides change
  // ends at half time: home attacks the yellow goal in the first half.
  std::array<int, 2> goals_by_half{};
  // Robot-ticks in which the side's cameras showed the ball (an orange
  // blob), and of those the ticks its recognition found no ball (a sanity
  // check refused it, or it could not be measured). A side bias in vision
  // shows here first (docs/behaviour.md, "Side bias").
  int64_t ball_in_view_ticks = 0;
  int64_t ball_unseen_ticks = 0;
  // Ticks each skill name (RobotOutputs::skill) ran, summed over the side's robots.
  std::map<std::string, int64_t> skills;
};

struct MatchOutcome {
  SideOutcome home;  // red
  SideOutcome away;  // blue
  int64_t ticks = 0;
};

// Called every kProgressTicks ticks with the ticks done.
constexpr int64_t kProgressTicks = 2500;
using MatchProgress = std::function<void(int64_t ticks)>;

// Called with every referee event (goals, penalties, drop balls, ...) as it is decided.
using MatchEvents = std::function<void(const referee::GameEvent& event)>;

// An error (and no outcome) when the engine's own parts disagree (a frame
// naming a GameState the referee never made): a match that did not run as
// a match has no figures to report.
Expected<MatchOutcome> play_match(const MatchEvalSetup& setup, const MatchProgress& progress = {},
                                  const MatchEvents& events = {});

// The seed of match `index` (0-based) of a series started from `base`.
uint64_t match_seed(uint64_t base, int index);

// Changing colours (`match-eval --alternate-sides`): the setup with the two
// teams (configs and teamcomm) swapped, so the away team plays red; and an
// outcome with its two sides swapped, to read a match played with
// swapped_sides(setup) from the original home team's side.
MatchEvalSetup swapped_sides(MatchEvalSetup setup);
MatchOutcome swapped_sides(MatchOutcome outcome);

}  // namespace legged::launch::eval
