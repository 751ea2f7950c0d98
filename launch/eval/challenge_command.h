// `legged challenge striker|collaboration|obstacles`: runs seeded trials of
// a RoboCup 2000 challenge with the in-process harness (challenge_eval.h)
// and reports each trial (scored and when, or the ball's distance to the
// goal at the limit), the success rate as the rules score a trial, the
// looser count of trials that scored a goal, the median time of the
// successes, and its target: a success rate of at least 90 % (striker,
// within 3 minutes) or 70 % (collaboration and obstacles, within 4). A
// collaboration trial succeeds when the shooter scores after the pass
// (challenge_eval.h) with each robot in its own half throughout; an
// obstacles trial when it scores without touching an obstacle.
// Exit: 0 when the target is met (or with --no-targets), 1 when missed.
// With --json one JSON object is the last line of stdout:
//   {"challenge","team","trials","seed","time_limit_s",
//    "results":[{"index","seed","scored","own_goal","time_s",
//                "ball_to_goal_m","kicks","contacts","outside_half_ticks",
//                "passed","success"}],
//    "summary":{"successes","success_rate","goals","median_time_s",
//               "median_ball_to_goal_m"},
//    "targets":{"success_rate":{"value","bound","limit","met"}},"wall_s"}
// Trial i uses seed trial_seed(--seed, i). Errors: "error: <where>: <what>"
// on stderr, exit 2 (unknown challenge, unknown team, bad value). Progress
// on stderr: a line per trial. --skills prints the robot-ticks per skill
// (obstacles: and the contacts by the skill run as each began); --trace N
// prints each trial's obstacle layout and every Nth tick's truth, belief
// and skill to stderr;
// --trial I runs only trial I of the series (to study one).
#pragma once

#include <cstdint>
#include <string>

#include "launch/eval/target_sheet.h"

namespace CLI {
class App;
}

namespace legged::launch {

struct ChallengeOptions {
  std::string challenge;  // striker | collaboration | obstacles
  std::string team = "unsw";
  int trials = 1;
  uint64_t seed = 1;
  double time_limit_s = 0.0;  // 0: the rules'
  std::string config_dir;
  bool skills = false;
  std::string avoid = "on";   // obstacles: on | off (off: the striker without planner and IR step-away)
  int trace_every_ticks = 0;  // > 0: print truth and belief every so many ticks (stderr)
  int only_trial = -1;        // >= 0: run just this trial index of the series
  ReportOptions report;
};

void add_challenge_options(CLI::App& sub, ChallengeOptions& o);
int run_challenge_command(ChallengeOptions o);

}  // namespace legged::launch
