// The shoot-out kick table: how often each team's striker scores a
// penalty kick against each kind of goalie, with the in-process kick
// simulator the tournament's shoot-outs use (referee/app/tournament/shootout_kick.h).
//
// REQUIRES: a ShootoutEvalSetup: the field, the robot, the strikers' team
//           configs, the goalies (a team config that plays, one held on its
//           line, or an empty goal), the number of kicks, the series seed
//           and the kick length.
// PROVIDES: evaluate_shootout_kicks(): one ShootoutEvalCell per striker and
//           goalie, with the goals scored in `kicks` kicks. Kick k (1-based)
//           of every cell uses kick_seed(seed, 0, k), the seed of the home
//           side's k-th kick of a shoot-out with match seed `seed`: so the
//           table shows exactly the kicks a tournament shoot-out with that
//           match seed would play for its home side.
// Pure and deterministic: the same setup gives the same table.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/config/robot_model.h"
#include "robot/core/team_config.h"
#include "common/field/field_model.h"
#include "referee/app/tournament/shootout_kick.h"
#include "robot/perception/robots/robot_distance.h"

namespace legged::launch {
// The tournament referee's penalty kick and shoot-out, evaluated here.
using referee::kick_seed;
using referee::KickOutcome;
using referee::KickSetup;
using referee::kKickDurationS;
using referee::ShootoutSetup;
using referee::simulate_kick;
using referee::simulate_shootout;
}  // namespace legged::launch

namespace legged::launch::eval {

// One goalie column of the table.
struct ShootoutGoalie {
  std::string label;               // "cmu", "held cmu", "empty goal"
  std::optional<TeamConfig> team;  // none: an empty goal
  bool plays = true;               // false: held on its line throughout
};

struct ShootoutEvalSetup {
  FieldModel field;
  RobotModel robot;
  robot::RobotDistanceFit robot_distance;  // the robots' loaded curve (robot_distance_file.h)
  std::vector<TeamConfig> strikers;
  std::vector<ShootoutGoalie> goalies;
  int kicks = 10;
  uint64_t seed = 7;
  double kick_duration_s = kKickDurationS;
};

struct ShootoutEvalCell {
  std::string striker;
  std::string goalie;
  int goals = 0;
  int kicks = 0;
  double mean_kick_s = 0.0;  // simulated time per kick, goal or not
};

// progress(striker index, goalie index) is called before each cell.
std::vector<ShootoutEvalCell> evaluate_shootout_kicks(
    const ShootoutEvalSetup& setup, const std::function<void(size_t, size_t)>& progress = {});

}  // namespace legged::launch::eval
