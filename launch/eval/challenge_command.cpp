// `legged challenge` (contract in challenge_command.h).
#include "launch/eval/challenge_command.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "common/cli/cli_support.h"
#include "launch/command_configs.h"
#include "common/core/statistics.h"
#include "common/core/timing.h"
#include "launch/eval/challenge_eval.h"
#include "launch/eval/target_sheet.h"

namespace legged::launch {
namespace {

double target_rate(eval::ChallengeKind k) { return k == eval::ChallengeKind::kStriker ? 0.9 : 0.7; }

// A success as the rules count it: a goal within the limit, without
// touching an obstacle (obstacles), and after the pass with each robot in
// its own half throughout (collaboration).
bool success(eval::ChallengeKind k, const eval::ChallengeOutcome& r) {
  switch (k) {
    case eval::ChallengeKind::kStriker:
      return r.scored;
    case eval::ChallengeKind::kObstacles:
      return r.scored && r.contacts == 0;
    case eval::ChallengeKind::kCollaboration:
      return r.scored && r.passed && r.outside_half_ticks == 0;
  }
  return false;
}

}  // namespace

void add_challenge_options(CLI::App& sub, ChallengeOptions& o) {
  sub.description(
      "run seeded trials of a RoboCup 2000 challenge (seed chapter 9) in one process (the real world and\n"
      "robot cores, bodies moved by their legs, the challenge behaviour of Program 2) and score them as the\n"
      "rules do: time to goal, or the ball's distance to the goal at the time limit");
  sub.add_option("challenge", o.challenge, "striker, collaboration or obstacles")->required();
  sub.add_option("--team", o.team, "team config the robots run, configs/teams/<name>.yaml")->capture_default_str();
  sub.add_option("--trials", o.trials, "number of trials (each its own random setup)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  sub.add_option("--seed", o.seed, "series seed (trial i uses a seed derived from it)")->capture_default_str();
  sub.add_option("--time-limit", o.time_limit_s, "seconds per trial (0: the rules' 180 s striker, 240 s others)")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  add_config_dir_option(sub, &o.config_dir);
  sub.add_flag(
      "--skills", o.skills,
      "print the robot-ticks each skill ran, over all trials (obstacles: and the skill each contact began in)");
  sub.add_option("--avoid", o.avoid, "obstacles: on, or off to run the plain striker among them (for comparison)")
      ->capture_default_str();
  sub.add_option("--trace", o.trace_every_ticks, "print truth, belief and skill every N ticks (stderr)")
      ->check(CLI::Range(0, 100000));
  sub.add_option("--trial", o.only_trial, "run only trial I (0-based) of the series")->check(CLI::Range(0, 9999));
  add_report_options(sub, &o.report);
}

int run_challenge_command(ChallengeOptions o) {
  eval::ChallengeSetup setup;
  if (!eval::parse_challenge_kind(o.challenge, &setup.kind)) {
    return cli::fail("challenge: '" + o.challenge + "' is not striker, collaboration or obstacles");
  }
  if (o.avoid != "on" && o.avoid != "off") return cli::fail("challenge: --avoid: '" + o.avoid + "' is not on or off");
  setup.avoid_obstacles = o.avoid == "on";
  if (o.trials < 1) return cli::fail("challenge: --trials: must be at least 1");
  if (!(o.time_limit_s >= 0.0)) return cli::fail("challenge: --time-limit: must be 0 or more seconds");
  auto configs = load_command_configs("challenge", o.config_dir, {{"--team", o.team}});
  if (!configs) return cli::fail(configs.status());
  setup.field = configs->field;
  setup.robot = configs->robot;
  setup.robot_distance = configs->robot_distance;
  setup.team = configs->teams[0];
  setup.time_limit_s = o.time_limit_s;
  const double limit_s = o.time_limit_s > 0.0 ? o.time_limit_s : eval::rules_time_limit_s(setup.kind);
  const char* kind = eval::challenge_kind_name(setup.kind);

  const auto start = std::chrono::steady_clock::now();  // for the report only, never a decision
  nlohmann::json list = nlohmann::json::array();
  std::vector<double> times, distances;
  std::map<std::string, int64_t> skills;
  std::map<std::string, int> contact_skills;
  int successes = 0, goals = 0;
  eval::ChallengeTrace trace;
  if (o.trace_every_ticks > 0) {
    trace = [&](const eval::ChallengeTraceRow& t) {
      if (t.tick % o.trace_every_ticks != 0) return;
      std::fprintf(stderr,
                   "trace t=%5.1f s robot %d truth (%5.2f %5.2f %4.0f deg) belief (%5.2f %5.2f %4.0f deg, conf %4.0f) "
                   "ball truth (%5.2f %5.2f) belief %s(%5.2f %5.2f) %s\n",
                   t.tick * 0.04, t.wire_id, t.truth.x_m, t.truth.y_m, rad_to_deg(t.truth.heading_rad),
                   t.belief.pose.x_m, t.belief.pose.y_m, rad_to_deg(t.belief.pose.heading_rad),
                   t.belief.pose_confidence, t.ball_truth_m.x, t.ball_truth_m.y, t.belief.ball_known ? "" : "unknown ",
                   t.belief.ball_m.x, t.belief.ball_m.y, t.skill.c_str());
    };
  }
  const int first = o.only_trial >= 0 ? o.only_trial : 0;
  if (o.only_trial >= 0) o.trials = 1;
  for (int i = first; i < first + o.trials; ++i) {
    setup.seed = eval::trial_seed(o.seed, i);
    if (o.trace_every_ticks > 0) {
      const eval::ChallengeLayout layout = eval::draw_challenge_setup(setup.kind, setup.field, setup.seed);
      for (const eval::PlacedRobot& r : layout.obstacles) {
        std::fprintf(stderr, "trace layout: obstacle robot %d at (%5.2f %5.2f %4.0f deg)\n", r.wire_id, r.pose.x_m,
                     r.pose.y_m, rad_to_deg(r.pose.heading_rad));
      }
    }
    const eval::ChallengeOutcome r = eval::run_challenge(
        setup,
        [&](int64_t ticks) {
          std::fprintf(stderr, "challenge %s: trial %d/%d: %.0f s played\n", kind, i + 1, o.trials, ticks * 0.04);
        },
        trace);
    for (const auto& [k, v] : r.skills) skills[k] += v;
    for (const auto& [k, v] : r.contact_skills) contact_skills[k] += v;
    const bool ok = success(setup.kind, r);
    successes += ok;
    goals += r.scored;
    if (ok) times.push_back(r.time_s);
    if (!r.scored) distances.push_back(r.ball_to_goal_m);
    char line[256];
    if (r.scored) {
      std::snprintf(line, sizeof line, "goal at %.1f s", r.time_s);
    } else {
      std::snprintf(line, sizeof line, "%s, ball %.2f m from the goal", r.own_goal ? "OWN GOAL" : "no goal",
                    r.ball_to_goal_m);
    }
    std::fprintf(stderr, "challenge %s: [%d/%d] %s\n", kind, i + 1, o.trials, line);
    std::printf("%3d  seed %20llu  %-36s kicks %d", i + 1, static_cast<unsigned long long>(setup.seed), line, r.kicks);
    if (setup.kind == eval::ChallengeKind::kObstacles) {
      std::printf("  contacts %d (closest %.2f m)", r.contacts, r.closest_gap_m);
    }
    if (setup.kind == eval::ChallengeKind::kCollaboration) {
      std::printf("  outside-half %.1f s  %s", r.outside_half_ticks * kTickS, r.passed ? "passed" : "no pass");
    }
    std::printf("\n");
    list.push_back({{"index", i},
                    {"seed", setup.seed},
                    {"scored", r.scored},
                    {"own_goal", r.own_goal},
                    {"time_s", r.time_s},
                    {"ball_to_goal_m", r.ball_to_goal_m},
                    {"kicks", r.kicks},
                    {"contacts", r.contacts},
                    {"closest_gap_m", r.closest_gap_m},
                    {"outside_half_ticks", r.outside_half_ticks},
                    {"passed", r.passed},
                    {"success", ok}});
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double rate = static_cast<double>(successes) / o.trials;
  TargetSheet targets;
  targets.add({"success_rate", rate, TargetBound::kAtLeast, target_rate(setup.kind), 0.0, TargetUnit::kFraction,
               std::to_string(successes) + " of " + std::to_string(o.trials)});
  std::printf("%s challenge, team %s, %d trials of %.0f s: %d succeeded (%.0f%%) as the rules score them, %d scored a "
              "goal; median time %.1f s; %.1f s wall\n",
              kind, o.team.c_str(), o.trials, limit_s, successes, 100 * rate, goals, median(times).value_or(0.0),
              wall_s);
  targets.print(stdout);
  if (o.skills) {
    int64_t total = 0;
    for (const auto& kv : skills) total += kv.second;
    std::printf("skills (robot-ticks):\n");
    for (const auto& [k, v] : skills) {
      std::printf("  %-28s %9lld  %5.1f%%\n", k.c_str(), static_cast<long long>(v),
                  100.0 * v / std::max<int64_t>(total, 1));
    }
    if (setup.kind == eval::ChallengeKind::kObstacles) {
      std::printf("contacts by the skill run as each began:\n");
      for (const auto& [k, v] : contact_skills) std::printf("  %-28s %9d\n", k.c_str(), v);
    }
  }
  nlohmann::json j;
  j["challenge"] = kind;
  j["team"] = o.team;
  j["trials"] = o.trials;
  j["seed"] = o.seed;
  j["time_limit_s"] = limit_s;
  j["results"] = list;
  j["summary"] = {{"successes", successes},
                  {"success_rate", rate},
                  {"median_time_s", median(times).value_or(0.0)},
                  {"goals", goals},
                  {"median_ball_to_goal_m", median(distances).value_or(0.0)}};
  j["wall_s"] = wall_s;
  return finish_report(targets, std::move(j), o.report);
}

}  // namespace legged::launch
