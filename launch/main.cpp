// legged: the one entry point for users (DESIGN section 9).
#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <vector>

#include "common/cli/cli_support.h"
#include "launch/eval/challenge_command.h"
#include "launch/eval/loc_eval_command.h"
#include "launch/eval/match_eval_command.h"
#include "launch/eval/kick_eval_command.h"
#include "launch/eval/shootout_eval_command.h"
#include "launch/eval/vision_eval_command.h"
#include "launch/eval/walk_eval_command.h"
#include "launch/eval/walk_optimise_command.h"
#include "launch/keys/keys_command.h"
#include "launch/match_command.h"
#include "launch/ref_command.h"
#include "launch/scenario/scenario_command.h"
#include "launch/tournament_command.h"
#include "launch/view/view_command.h"
#include "launch/frame/view_frame_command.h"

namespace {

// One subcommand: its options live as long as main; run() is called when
// the command line chose it.
struct Subcommand {
  CLI::App* app;
  std::function<int()> run;
};

// Every subcommand has one shape: XOptions, add_X_options(sub, options)
// registering its options (and a longer description, if it has one) on
// the subcommand, and run_X(options) returning the exit code: parse, then
// load its configs (launch/command_configs.h), run, report (a table, and
// with --json one JSON object on the last line: eval/target_sheet.h).
template <class Options>
void add(CLI::App& app, std::vector<Subcommand>& commands, const char* name, const char* summary,
         void (*add_options)(CLI::App&, Options&), int (*run)(Options)) {
  auto options = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(name, summary);
  add_options(*sub, *options);
  // A longer description set by add_options goes below the subcommand's
  // options; the one-line summary stays what `legged --help` lists.
  if (sub->get_description() != summary) {
    sub->footer(sub->get_description());
    sub->description(summary);
  }
  commands.push_back({sub, [options, run] { return run(*options); }});
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "legged: play, test and study UNSW United 2000 robot soccer as a distributed system.\n"
      "Every robot is its own process; a Box2D world server and a referee run the match;\n"
      "they talk over Fast DDS on this machine only (configs/dds/loopback.xml).\n\n"
      "  legged match [--home unsw --away cmu] [--half 600] [--seed N] [--camera image|blobs] [--realtime]\n"
      "  legged tournament [configs/tournaments/robocup2000.yaml] [--jobs N] [--half S] [--out DIR] [--resume]\n"
      "  legged view FILE.mcap|FILE.jsonl | --domain N   (watch a match in the browser: docs/viewer.md)\n"
      "  legged ref [--domain N] <command> [args]   (pause, resume, goal red, penalize blue 2, status, ...)\n"
      "  legged scenario FILE.yaml... [--junit OUT.xml] [--json]   (scenario tests: docs/scenarios.md)\n"
      "  legged keys init [--dir DIR]                (DDS-Security keys for --secure: docs/security.md)\n"
      "  legged loc-eval [--localiser seed|mcl|all] [--seed N] [--camera blobs] [--json]\n"
      "  legged match-eval [--home unsw --away simple] [--matches N] [--half S] [--teamcomm-home on|off] [--json]\n"
      "  legged challenge striker|collaboration|obstacles [--trials N] [--seed S] [--json]\n"
      "  legged shootout-eval [--strikers unsw,cmu] [--goalies cmu,held:cmu,none] [--kicks N] [--json]\n"
      "  legged kick-eval [--model legs|triggered] [--team unsw] [--kicks N] [--offsets-mm 0,10,20] [--json]\n"
      "  legged vision-eval [--seed 77] [--frames 1000] [--lighting 1.0,0.7,0.4] [--json]\n"
      "  legged view-frame [--seed 77] [--frame I] [--lighting L] [--out DIR]\n"
      "  legged walk-eval [--seed N] [--seconds S] [--motor-dps D] [--slip F] [--fit-calibration] [--json]\n"
      "  legged walk-optimise [--walk-type 0|1] [--seed N] [--evaluations N] [--out FILE] [--json]\n",
      "legged"};
  app.require_subcommand(1);
  namespace launch = legged::launch;
  std::vector<Subcommand> commands;
  add(app, commands, "match", "play one match: worldsim, referee and six robot processes", launch::add_match_options,
      launch::run_match);
  add(app, commands, "loc-eval", "evaluate the localisers against worldsim ground truth",
      launch::add_loc_eval_options, launch::run_loc_eval);
  add(app, commands, "walk-eval", "evaluate the walk with bodies moved by their legs against the seed's speeds",
      launch::add_walk_eval_options, launch::run_walk_eval);
  add(app, commands, "walk-optimise",
      "search PG and the stance in simulation for the fastest stable walk; save a walk profile",
      launch::add_walk_optimise_options, launch::run_walk_optimise);
  add(app, commands, "match-eval", "play N seeded matches between two team configs in one process and score them",
      launch::add_match_eval_options, launch::run_match_eval);
  add(app, commands, "challenge", "run seeded trials of a RoboCup 2000 challenge in one process and score them",
      launch::add_challenge_options, launch::run_challenge_command);
  add(app, commands, "shootout-eval", "the penalty-kick table: goals per striker team against each goalie",
      launch::add_shootout_eval_options, launch::run_shootout_eval);
  add(app, commands, "kick-eval", "seeded kicks from the seed's set-up: how often the ball goes forward over 1 m",
      launch::add_kick_eval_options, launch::run_kick_eval);
  add(app, commands, "vision-eval",
      "evaluate the onboard vision on held-out rendered images against their ground truth",
      launch::add_vision_eval_options, launch::run_vision_eval);
  add(app, commands, "view-frame", "one frame of what a robot sees as a PNG (camera, classes, objects)",
      launch::add_view_frame_options, launch::run_view_frame);
  add(app, commands, "view", "watch a match in the browser, live (--domain N) or a replay of its log (FILE)",
      launch::view::add_view_options, launch::view::run_view);
  add(app, commands, "tournament", "play a whole tournament over DDS: the draw, the pools and the knockout",
      launch::add_tournament_options, launch::run_tournament);
  add(app, commands, "ref", "inject a referee command into a running match and print the referee's answer",
      launch::add_ref_options, launch::run_ref);
  add(app, commands, "scenario", "run scenario tests over the real processes (docs/scenarios.md)",
      launch::add_scenario_options, launch::run_scenarios);
  add(app, commands, "keys", "DDS-Security keys: `legged keys init` (docs/security.md)", launch::add_keys_options,
      launch::run_keys);
  if (auto code = legged::cli::parse(app, argc, argv)) return *code;
  for (const Subcommand& c : commands) {
    if (c.app->parsed()) return c.run();
  }
  return legged::cli::kExitBadInput;
}
