// `legged kick-eval` (contract in kick_eval_command.h).
#include "launch/eval/kick_eval_command.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>

#include "common/cli/cli_support.h"
#include "launch/command_configs.h"
#include "launch/eval/kick_eval.h"
#include "launch/eval/target_sheet.h"

namespace legged::launch {

namespace {

constexpr double kSeedRate = 0.80;       // section 6.4: "effective about 80 % of the time"
constexpr double kSeedRateBand = 0.125;  // within 10 points of it: 0.125 x 0.8

std::optional<worldsim::KickModel> parse_model(const std::string& name) {
  if (name == "triggered") return worldsim::KickModel::kTriggered;
  if (name == "legs") return worldsim::KickModel::kLegContact;
  return std::nullopt;
}

}  // namespace

void add_kick_eval_options(CLI::App& sub, KickEvalOptions& o) {
  sub.description(
      "seeded kicks from the seed's set-up (the ball between the front legs, touching the chest), each\n"
      "played on the lockstep engine: per lateral offset of the ball the share of kicks that move it\n"
      "forward over 1 m within 15 degrees of the aim, against the seed's \"about 80 %\"");
  sub.add_option("--model", o.model,
                 "the world's kick: legs (the front forearms' contact) or triggered (a trigger with a success "
                 "probability)")
      ->check(CLI::IsMember({"legs", "triggered"}))
      ->capture_default_str();
  sub.add_option("--team", o.team, "the kicking team's config (its stance and motion stage)")->capture_default_str();
  sub.add_option("--kicks", o.kicks, "kicks per offset")->check(CLI::Range(1, 100000))->capture_default_str();
  sub.add_option("--seed", o.seed, "seed of the kicks (world slip, the ball's gap and jitter)")->capture_default_str();
  sub.add_option("--offsets-mm", o.offsets_mm, "the ball's lateral offsets from the body axis, mm")
      ->delimiter(',')
      ->check(CLI::Range(-60.0, 60.0))
      ->capture_default_str();
  add_config_dir_option(sub, &o.config_dir);
  add_report_options(sub, &o.report);
}

int run_kick_eval(KickEvalOptions o) {
  const auto model = parse_model(o.model);
  if (!model) return cli::fail("kick-eval: --model: " + o.model + " is neither legs nor triggered");
  if (o.offsets_mm.empty()) return cli::fail("kick-eval: --offsets-mm: no offset given");
  auto configs = load_command_configs("kick-eval", o.config_dir, {{"--team", o.team}});
  if (!configs) return cli::fail(configs.status());

  eval::KickEvalSetup setup;
  setup.field = configs->field;
  setup.robot = configs->robot;
  setup.team = configs->teams[0];
  setup.physics.kick_model = *model;
  setup.seed = o.seed;
  setup.kicks = o.kicks;
  std::vector<eval::KickOffsetResult> results;
  for (size_t i = 0; i < o.offsets_mm.size(); ++i) {
    results.push_back(eval::run_kicks(setup, o.offsets_mm[i], static_cast<int>(i)));
    if (!results.back().error.empty()) return cli::fail("kick-eval: " + results.back().error, cli::kExitFailed);
    std::fprintf(stderr, "kick-eval: offset %.0f mm: %d of %d kicks\n", o.offsets_mm[i], results.back().successes,
                 o.kicks);
  }

  std::printf("kick-eval: model %s, team %s, %d kicks per offset, seed %llu\n", o.model.c_str(), o.team.c_str(),
              o.kicks, static_cast<unsigned long long>(o.seed));
  std::printf("success: forward over %.1f m within %.0f deg of the aim\n", eval::kSuccessDistanceM,
              rad_to_deg(eval::kSuccessAngleRad));
  std::printf("%10s %8s %12s %14s\n", "offset_mm", "rate", "mean_dist_m", "mean_|angle|_deg");
  nlohmann::json offsets = nlohmann::json::array();
  for (const auto& r : results) {
    std::printf("%10.0f %7.1f%% %12.2f %14.1f\n", r.offset_mm, 100.0 * r.rate(), r.mean_distance_m,
                r.mean_abs_angle_deg);
    offsets.push_back({{"offset_mm", r.offset_mm},
                       {"rate", r.rate()},
                       {"successes", r.successes},
                       {"mean_distance_m", r.mean_distance_m},
                       {"mean_abs_angle_deg", r.mean_abs_angle_deg}});
  }
  TargetSheet targets;
  const eval::KickOffsetResult* centred = nullptr;
  for (const auto& r : results) centred = r.offset_mm == 0.0 ? &r : centred;
  if (centred) {
    targets.add({"kick_rate_centred", centred->rate(), TargetBound::kWithin, kSeedRate, kSeedRateBand,
                 TargetUnit::kFraction, "the seed's about 80 %, within 10 points"});
  }
  std::printf("\n");
  targets.print(stdout, "the target is stated at offset 0");
  return finish_report(
      targets, {{"model", o.model}, {"team", o.team}, {"seed", o.seed}, {"kicks", o.kicks}, {"offsets", offsets}},
      o.report);
}

}  // namespace legged::launch
