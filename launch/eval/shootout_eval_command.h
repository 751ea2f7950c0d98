// `legged shootout-eval`: the penalty-kick table of the tournament's
// shoot-outs (shootout_eval.h): for each striker team and each goalie, the
// goals scored in --kicks seeded kicks, simulated in process with the real
// world and robot brains (referee/app/tournament/shootout_kick.h).
//
//   --strikers a,b,...   team configs that take the kicks (default: all of
//                        configs/teams)
//   --goalies  x,y,...   per column: <team> (its goalie plays its Goalie
//                        role once the ball is touched), held:<team> (held
//                        on its line throughout), none (an empty goal);
//                        default cmu,unsw,held:cmu
//   --kicks N --seed S   kick k uses kick_seed(S, 0, k): the home side's
//                        k-th kick of a shoot-out with match seed S
//   --duration S         PLAYING time of one kick (default the tournament's)
// With --json one JSON object is the last line of stdout:
//   {"kicks","seed","duration_s","strikers":[...],"goalies":[...],
//    "cells":[{"striker","goalie","goals","kicks","mean_kick_s"}],"wall_s",
//    "targets":{}} (the table states no target).
// Errors: "error: shootout-eval: <what>" on stderr, exit 2 (unknown team,
// empty list, bad number). Progress on stderr: a line per cell.
#pragma once

#include <cstdint>
#include <string>

#include "launch/eval/target_sheet.h"

#include "referee/app/tournament/shootout_kick.h"

namespace CLI {
class App;
}

namespace legged::launch {

struct ShootoutEvalOptions {
  std::string strikers;  // empty: every team config
  std::string goalies = "cmu,unsw,held:cmu";
  int kicks = 10;
  uint64_t seed = 7;
  double duration_s = referee::kKickDurationS;
  std::string config_dir;
  ReportOptions report;  // --json (no targets stated)
};

void add_shootout_eval_options(CLI::App& sub, ShootoutEvalOptions& o);
int run_shootout_eval(ShootoutEvalOptions o);

}  // namespace legged::launch
