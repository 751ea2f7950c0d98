// legged: the one entry point for users (DESIGN section 9).
#include <CLI/CLI.hpp>

#include "common/cli/cli_support.h"
#include "launch/eval/challenge_command.h"
#include "launch/eval/loc_eval_command.h"
#include "launch/eval/match_eval_command.h"
#include "launch/eval/vision_eval_command.h"
#include "launch/eval/walk_eval_command.h"
#include "launch/eval/walk_optimise_command.h"
#include "launch/match_command.h"
#include "launch/ref_command.h"
#include "launch/tournament_command.h"
#include "tools/view_frame/view_frame_command.h"

int main(int argc, char** argv) {
  CLI::App app{
      "legged: play, test and study UNSW United 2000 robot soccer as a distributed system.\n"
      "Every robot is its own process; a Box2D world server and a referee run the match;\n"
      "they talk over Fast DDS on this machine only (configs/dds/loopback.xml).\n\n"
      "  legged match [--home unsw --away cmu] [--half 600] [--seed N] [--camera image|blobs] [--realtime]\n"
      "  legged tournament [configs/tournaments/robocup2000.yaml] [--jobs N] [--half S] [--out DIR] [--resume]\n"
      "  legged ref [--domain N] <command> [args]   (pause, resume, goal red, penalize blue 2, status, ...)\n"
      "  legged loc-eval [--localiser seed|mcl|all] [--seed N] [--camera blobs] [--json]\n"
      "  legged match-eval [--home unsw --away simple] [--matches N] [--half S] [--teamcomm-home on|off] [--json]\n"
      "  legged challenge striker|collaboration|obstacles [--trials N] [--seed S] [--json]\n"
      "  legged vision-eval [--seed 77] [--frames 1000] [--lighting 1.0,0.7,0.4] [--json]\n"
      "  legged view-frame [--seed 77] [--frame I] [--lighting L] [--out DIR]\n"
      "  legged walk-eval [--seed N] [--seconds S] [--motor-dps D] [--slip F] [--fit-calibration] [--json]\n"
      "  legged walk-optimise [--walk-type 0|1] [--seed N] [--evaluations N] [--out FILE] [--json]\n",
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
  legged::launch::WalkOptimiseOptions walk_optimise;
  CLI::App* walk_optimise_cmd = app.add_subcommand(
      "walk-optimise", "search PG and the stance in simulation for the fastest stable walk; save a walk profile");
  legged::launch::add_walk_optimise_options(*walk_optimise_cmd, walk_optimise);
  legged::launch::MatchEvalOptions match_eval;
  CLI::App* match_eval_cmd =
      app.add_subcommand("match-eval", "play N seeded matches between two team configs in one process and score them");
  legged::launch::add_match_eval_options(*match_eval_cmd, match_eval);
  legged::launch::ChallengeOptions challenge;
  CLI::App* challenge_cmd =
      app.add_subcommand("challenge", "run seeded trials of a RoboCup 2000 challenge in one process and score them");
  legged::launch::add_challenge_options(*challenge_cmd, challenge);
  legged::launch::VisionEvalOptions vision_eval;
  CLI::App* vision_eval_cmd = app.add_subcommand(
      "vision-eval", "evaluate the onboard vision on held-out rendered images against their ground truth");
  legged::launch::add_vision_eval_options(*vision_eval_cmd, vision_eval);
  legged::launch::ViewFrameOptions view_frame;
  CLI::App* view_frame_cmd =
      app.add_subcommand("view-frame", "one frame of what a robot sees as a PNG (camera, classes, objects)");
  legged::launch::add_view_frame_options(*view_frame_cmd, view_frame);
  legged::launch::TournamentOptions tournament;
  CLI::App* tournament_cmd = legged::launch::add_tournament_command(app, tournament);
  legged::launch::RefOptions ref;
  CLI::App* ref_cmd = legged::launch::add_ref_command(app, ref);
  if (auto code = legged::cli::parse(app, argc, argv)) return *code;
  if (ref_cmd->parsed()) return legged::launch::run_ref(ref);
  if (match_cmd->parsed()) return legged::launch::run_match(match);
  if (loc_eval_cmd->parsed()) return legged::launch::run_loc_eval(loc_eval);
  if (walk_eval_cmd->parsed()) return legged::launch::run_walk_eval(walk_eval);
  if (walk_optimise_cmd->parsed()) return legged::launch::run_walk_optimise(walk_optimise);
  if (match_eval_cmd->parsed()) return legged::launch::run_match_eval(match_eval);
  if (challenge_cmd->parsed()) return legged::launch::run_challenge_command(challenge);
  if (vision_eval_cmd->parsed()) return legged::launch::run_vision_eval(vision_eval);
  if (view_frame_cmd->parsed()) return legged::launch::run_view_frame(view_frame);
  if (tournament_cmd->parsed()) return legged::launch::run_tournament(tournament);
  return legged::cli::kExitBadInput;
}
