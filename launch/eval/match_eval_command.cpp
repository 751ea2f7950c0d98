// `legged match-eval` (contract in match_eval_command.h).
#include "launch/eval/match_eval_command.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <map>
#include <cstdio>
#include <vector>

#include "common/cli/cli_support.h"
#include "launch/command_configs.h"
#include "launch/eval/match_eval.h"
#include "launch/eval/target_sheet.h"

namespace legged::launch {
namespace {

bool parse_on_off(const std::string& text, bool* out) {
  if (text == "on") return *out = true, true;
  if (text == "off") return *out = false, true;
  return false;
}

// The share of the ticks with the ball in view in which it was not recognised.
double unseen_share(int64_t unseen_ticks, int64_t in_view_ticks) {
  return in_view_ticks > 0 ? static_cast<double>(unseen_ticks) / in_view_ticks : 0.0;
}

// One match's side added into a series total (possession averaged over
// `matches`).
void add_to(eval::SideOutcome* total, const eval::SideOutcome& one, int matches) {
  total->goals += one.goals;
  total->possession += one.possession / matches;
  total->kicks += one.kicks;
  total->penalties += one.penalties;
  total->refused_reports += one.refused_reports;
  for (int h = 0; h < 2; ++h) total->goals_by_half[h] += one.goals_by_half[h];
  total->ball_in_view_ticks += one.ball_in_view_ticks;
  total->ball_unseen_ticks += one.ball_unseen_ticks;
  for (const auto& [k, v] : one.skills) total->skills[k] += v;
}

// A match's side as JSON fields named <side>_goals, <side>_possession, ...
void put_side(nlohmann::json* j, const std::string& side, const eval::SideOutcome& o) {
  (*j)[side + "_goals"] = o.goals;
  (*j)[side + "_possession"] = o.possession;
  (*j)[side + "_kicks"] = o.kicks;
  (*j)[side + "_penalties"] = o.penalties;
  (*j)[side + "_refused_reports"] = o.refused_reports;
  (*j)[side + "_goals_by_half"] = o.goals_by_half;
  (*j)[side + "_ball_in_view_ticks"] = o.ball_in_view_ticks;
  (*j)[side + "_ball_unseen_ticks"] = o.ball_unseen_ticks;
}

}  // namespace

void add_match_eval_options(CLI::App& sub, MatchEvalOptions& o) {
  sub.description(
      "play N seeded matches between two team configs in one process (the real world, robot and referee\n"
      "cores; bodies moved by their legs; teammates' reports one tick late through teamcomm's mailbox)\n"
      "and report the home side's wins, draws, losses, goals and possession");
  sub.add_option("--home", o.home, "home team config (red), configs/teams/<name>.yaml")->capture_default_str();
  sub.add_option("--away", o.away, "away team config (blue)")->capture_default_str();
  sub.add_option("--matches", o.matches, "number of matches")->check(CLI::Range(1, 1000))->capture_default_str();
  sub.add_option("--half", o.half_s, "seconds of playing time per half")
      ->check(CLI::Range(1.0, 3600.0))
      ->capture_default_str();
  sub.add_option("--seed", o.seed, "series seed (match i uses a seed derived from it)")->capture_default_str();
  sub.add_option("--teamcomm-home", o.teamcomm_home, "team messages for the home side: on or off")
      ->capture_default_str();
  sub.add_option("--teamcomm-away", o.teamcomm_away, "team messages for the away side: on or off")
      ->capture_default_str();
  add_config_dir_option(sub, &o.config_dir);
  sub.add_flag("--skills", o.skills, "print the robot-ticks each skill ran, per side, over all matches");
  sub.add_flag("--events", o.events, "print every referee event (goals, penalties and their reasons, ...) to stderr");
  sub.add_flag("--alternate-sides", o.alternate_sides,
               "change colours every other match: matches 2, 4, ... put --home's team in blue (with its\n"
               "teamcomm setting); results stay those of --home's team");
  sub.add_option("--min-wins", o.min_wins, "target: the home side wins at least N of the matches (exit 1 if not)")
      ->check(CLI::Range(0, 1000));
  sub.add_option("--max-losses", o.max_losses, "target: the home side loses at most N of the matches (exit 1 if not)")
      ->check(CLI::Range(0, 1000));
  add_report_options(sub, &o.report);
}

int run_match_eval(MatchEvalOptions o) {
  eval::MatchEvalSetup setup;
  if (!parse_on_off(o.teamcomm_home, &setup.teamcomm_home)) {
    return cli::fail("match-eval: --teamcomm-home: '" + o.teamcomm_home + "' is not on or off");
  }
  if (!parse_on_off(o.teamcomm_away, &setup.teamcomm_away)) {
    return cli::fail("match-eval: --teamcomm-away: '" + o.teamcomm_away + "' is not on or off");
  }
  auto configs = load_command_configs("match-eval", o.config_dir, {{"--home", o.home}, {"--away", o.away}});
  if (!configs) return cli::fail(configs.status());
  setup.home = configs->teams[0];
  setup.away = configs->teams[1];
  setup.field = configs->field;
  setup.robot = configs->robot;
  setup.robot_distance = configs->robot_distance;
  setup.rules = configs->rules;
  setup.rules.half_s = o.half_s;

  const auto start = std::chrono::steady_clock::now();  // for the report only, never a decision
  std::vector<eval::MatchOutcome> results;
  int wins = 0, draws = 0, losses = 0;
  nlohmann::json list = nlohmann::json::array();
  eval::SideOutcome home_total, away_total;
  for (int i = 0; i < o.matches; ++i) {
    setup.seed = eval::match_seed(o.seed, i);
    const bool home_in_blue = o.alternate_sides && i % 2 == 1;
    const Expected<eval::MatchOutcome> played = eval::play_match(home_in_blue ? eval::swapped_sides(setup) : setup,
                                                       [&](int64_t ticks) {
      std::fprintf(stderr, "match-eval: match %d/%d: %lld ticks\n", i + 1, o.matches, static_cast<long long>(ticks));
    }, [&](const referee::GameEvent& e) {
      if (!o.events) return;
      std::fprintf(stderr, "match-eval: match %d/%d: tick %lld: %s: %s\n", i + 1, o.matches,
                   static_cast<long long>(e.tick), referee_event_type_name(e.type), e.detail.c_str());
    });
    if (!played) return cli::fail(played.status(), cli::kExitFailed);
    const eval::MatchOutcome r = home_in_blue ? eval::swapped_sides(*played) : *played;
    add_to(&home_total, r.home, o.matches);
    add_to(&away_total, r.away, o.matches);
    wins += r.home.goals > r.away.goals;
    draws += r.home.goals == r.away.goals;
    losses += r.home.goals < r.away.goals;
    std::fprintf(stderr, "match-eval: [%d/%d] %s %d - %d %s (possession %.0f%% / %.0f%%)\n", i + 1, o.matches,
                 o.home.c_str(), r.home.goals, r.away.goals, o.away.c_str(), 100 * r.home.possession,
                 100 * r.away.possession);
    std::printf("%3d  seed %20llu  %s%s %2d - %2d %s  halves %d-%d / %d-%d  possession %3.0f%% / %3.0f%%"
                "  kicks %d / %d  penalties %d / %d  refused reports %d / %d  ball unseen %3.0f%% / %3.0f%%\n",
                i + 1, static_cast<unsigned long long>(setup.seed), o.home.c_str(), home_in_blue ? " (blue)" : "",
                r.home.goals, r.away.goals, o.away.c_str(), r.home.goals_by_half[0], r.away.goals_by_half[0],
                r.home.goals_by_half[1], r.away.goals_by_half[1], 100 * r.home.possession, 100 * r.away.possession,
                r.home.kicks, r.away.kicks, r.home.penalties, r.away.penalties, r.home.refused_reports,
                r.away.refused_reports,
                100.0 * unseen_share(r.home.ball_unseen_ticks, r.home.ball_in_view_ticks),
                100.0 * unseen_share(r.away.ball_unseen_ticks, r.away.ball_in_view_ticks));
    nlohmann::json match = {{"index", i}, {"seed", setup.seed}, {"home_colour", home_in_blue ? "blue" : "red"}};
    put_side(&match, "home", r.home);
    put_side(&match, "away", r.away);
    match["ticks"] = r.ticks;
    list.push_back(match);
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s (teamcomm %s) vs %s (teamcomm %s), %d matches of 2 x %.0f s: %d won, %d drawn, %d lost; "
              "goals %d - %d; possession %.0f%% / %.0f%%; %.1f s wall\n",
              o.home.c_str(), o.teamcomm_home.c_str(), o.away.c_str(), o.teamcomm_away.c_str(), o.matches, o.half_s,
              wins, draws, losses, home_total.goals, away_total.goals, 100 * home_total.possession,
              100 * away_total.possession, wall_s);
  std::printf("goals by half%s: first %d - %d, second %d - %d; ball in view but unseen %.1f%% / %.1f%%\n",
              o.alternate_sides ? " (colours alternated)" : " (red attacks the yellow goal in the first)",
              home_total.goals_by_half[0], away_total.goals_by_half[0], home_total.goals_by_half[1],
              away_total.goals_by_half[1],
              100.0 * unseen_share(home_total.ball_unseen_ticks, home_total.ball_in_view_ticks),
              100.0 * unseen_share(away_total.ball_unseen_ticks, away_total.ball_in_view_ticks));
  // Targets only when asked for: a series states what its user expects.
  TargetSheet targets;
  if (o.min_wins >= 0) {
    targets.add({"home_wins", static_cast<double>(wins), TargetBound::kAtLeast, static_cast<double>(o.min_wins), 0.0,
                 TargetUnit::kCount, "of " + std::to_string(o.matches)});
  }
  if (o.max_losses >= 0) {
    targets.add({"home_losses", static_cast<double>(losses), TargetBound::kAtMost, static_cast<double>(o.max_losses),
                 0.0, TargetUnit::kCount, "of " + std::to_string(o.matches)});
  }
  if (!targets.empty()) targets.print(stdout);
  if (o.skills) {
    for (const auto& [side, skills] : {std::pair{&o.home, &home_total.skills}, std::pair{&o.away, &away_total.skills}}) {
      int64_t total = 0;
      for (const auto& kv : *skills) total += kv.second;
      std::printf("skills of %s (robot-ticks):\n", side->c_str());
      for (const auto& [k, v] : *skills) {
        std::printf("  %-28s %9lld  %5.1f%%\n", k.c_str(), static_cast<long long>(v), 100.0 * v / std::max<int64_t>(total, 1));
      }
    }
  }
  nlohmann::json j;
  j["home"] = o.home;
  j["away"] = o.away;
  j["matches"] = o.matches;
  j["half_s"] = o.half_s;
  j["seed"] = o.seed;
  j["teamcomm_home"] = setup.teamcomm_home;
  j["teamcomm_away"] = setup.teamcomm_away;
  j["alternate_sides"] = o.alternate_sides;
  j["results"] = list;
  j["summary"] = {{"home_wins", wins},         {"draws", draws},
                  {"home_losses", losses},     {"home_goals", home_total.goals},
                  {"away_goals", away_total.goals}, {"home_possession", home_total.possession},
                  {"away_possession", away_total.possession},
                  {"home_goals_by_half", home_total.goals_by_half},
                  {"away_goals_by_half", away_total.goals_by_half},
                  {"home_ball_unseen_share", unseen_share(home_total.ball_unseen_ticks, home_total.ball_in_view_ticks)},
                  {"away_ball_unseen_share", unseen_share(away_total.ball_unseen_ticks, away_total.ball_in_view_ticks)}};
  j["wall_s"] = wall_s;
  return finish_report(targets, std::move(j), o.report);
}

}  // namespace legged::launch
