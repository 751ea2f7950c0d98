// legged: the one entry point for users (DESIGN section 9).
#include <CLI/CLI.hpp>

#include "common/cli/cli_support.h"
#include "launch/eval/loc_eval_command.h"
#include "launch/eval/walk_eval_command.h"
#include "launch/match_command.h"
#include "launch/ref_command.h"
#include "launch/tournament_command.h"

int main(int argc, char** argv) {
  CLI::App app{
      "legged: play, test and study UNSW United 2000 robot soccer as a distributed system.\n"
      "Every robot is its own process; a Box2D world server and a referee run the match;\n"
      "they talk over Fast DDS on this machine only (configs/dds/loopback.xml).\n\n"
      "  legged match [--home unsw --away cmu] [--half 600] [--seed N] [--realtime]\n"
      "  legged tournament [configs/tournaments/robocup2000.yaml] [--jobs N] [--half S] [--out DIR] [--resume]\n"
      "  legged ref [--domain N] <command> [args]   (pause, resume, goal red, penalize blue 2, status, ...)\n"
      "  legged loc-eval [--localiser seed|mcl|all] [--seed N] [--camera blobs] [--json]\n"
      "  legged walk-eval [--seed N] [--seconds S] [--motor-dps D] [--slip F] [--json]\n",
      "legged"};
  app.require_subcommand(1);
  legged::launch::MatchOptions match;
  CLI::App* match_cmd = app.add_subcommand("match", "play one match: worldsim, referee and six robot processes");
  legged::launch::add_match_options(*match_cmd, match);
  legged::launch::LocEvalOptions loc_eval;
  CLI::App* loc_eval_cmd = app.add_subcommand("loc-eval", "evaluate the localisers against worldsim ground truth");
  legged::launch::add_loc_eval_options(*loc_eval_cmd, loc_eval);
  legged::launch::WalkEvalOptions walk_eval;
  CLI::App* walk_eval_cmd =
      app.add_subcommand("walk-eval", "evaluate the walk with bodies moved by their legs against the seed's speeds");
  legged::launch::add_walk_eval_options(*walk_eval_cmd, walk_eval);
  legged::launch::TournamentOptions tournament;
  CLI::App* tournament_cmd = legged::launch::add_tournament_command(app, tournament);
  legged::launch::RefOptions ref;
  CLI::App* ref_cmd = legged::launch::add_ref_command(app, ref);
  if (auto code = legged::cli::parse(app, argc, argv)) return *code;
  if (ref_cmd->parsed()) return legged::launch::run_ref(ref);
  if (match_cmd->parsed()) return legged::launch::run_match(match);
  if (loc_eval_cmd->parsed()) return legged::launch::run_loc_eval(loc_eval);
  if (walk_eval_cmd->parsed()) return legged::launch::run_walk_eval(walk_eval);
  if (tournament_cmd->parsed()) return legged::launch::run_tournament(tournament);
  return legged::cli::kExitBadInput;
}
