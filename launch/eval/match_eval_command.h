// `legged match-eval`: plays N seeded matches between two team configs
// with the in-process harness (match_eval.h: the real world, brain and
// referee cores in one process, teammates' reports one tick late through
// teamcomm's mailbox) and reports wins, draws, losses, goals and
// possession for the home side. With --json one JSON object is the last
// line of stdout:
//   {"home","away","matches","half_s","seed","teamcomm_home","teamcomm_away",
//    "alternate_sides",
//    "results":[{"index","seed","home_colour","home_goals","away_goals",
//                "home_possession","away_possession","home_kicks","away_kicks",
//                "home_penalties","away_penalties","home_refused_reports",
//                "away_refused_reports","home_goals_by_half","away_goals_by_half",
//                "home_ball_in_view_ticks","away_ball_in_view_ticks",
//                "home_ball_unseen_ticks","away_ball_unseen_ticks","ticks"}],
//    "summary":{"home_wins","draws","home_losses","home_goals","away_goals",
//               "home_possession","away_possession","home_goals_by_half",
//               "away_goals_by_half","home_ball_unseen_share",
//               "away_ball_unseen_share"},
//    "targets":{"home_wins"|"home_losses":{"value","bound","limit","met"}},"wall_s"}
// Targets are the caller's: --min-wins N and --max-losses N. Exit 1 when
// one is missed (0 with --no-targets or without targets).
// "home" is always --home's team; it plays red unless --alternate-sides
// puts it in blue (matches 2, 4, ...: "home_colour"), with its own
// teamcomm setting. Goals by half are [first, second]; red attacks the
// yellow goal in the first half. Ball unseen: the share of a side's
// robot-ticks with the ball in its camera's blobs in which recognition
// found no ball (match_eval.h).
// Match i is played with seed match_seed(--seed, i). Errors: "error:
// <where>: <what>" on stderr, exit 2 (unknown team, bad value). Progress on
// stderr: a line per match and every kProgressTicks ticks. --skills prints
// how many robot-ticks each skill ran per side, over all matches.
#pragma once

#include <cstdint>
#include <string>

#include "launch/eval/target_sheet.h"

namespace CLI {
class App;
}

namespace legged::launch {

struct MatchEvalOptions {
  std::string home = "unsw";
  std::string away = "simple";
  int matches = 10;
  double half_s = 600.0;
  uint64_t seed = 1;
  std::string teamcomm_home = "on";
  std::string teamcomm_away = "on";
  std::string config_dir;
  bool skills = false;  // print the ticks per skill of each side
  bool events = false;  // print every referee event to stderr
  bool alternate_sides = false;  // --home's team in blue in every other match
  int min_wins = -1;    // >= 0: target, the home side wins at least this many
  int max_losses = -1;  // >= 0: target, the home side loses at most this many
  ReportOptions report;
};

void add_match_eval_options(CLI::App& sub, MatchEvalOptions& o);
int run_match_eval(MatchEvalOptions o);

}  // namespace legged::launch
