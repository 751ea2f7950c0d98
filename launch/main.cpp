// legged: the one entry point for users (DESIGN section 9).
#include <CLI/CLI.hpp>

#include "common/cli/cli_support.h"
#include "launch/match_command.h"

int main(int argc, char** argv) {
  CLI::App app{
      "legged: play, test and study UNSW United 2000 robot soccer as a distributed system.\n"
      "Every robot is its own process; a Box2D world server and a referee run the match;\n"
      "they talk over Fast DDS on this machine only (configs/dds/loopback.xml).\n\n"
      "  legged match [--home unsw --away cmu] [--half 600] [--seed N] [--realtime]\n",
      "legged"};
  app.require_subcommand(1);
  legged::launch::MatchOptions match;
  CLI::App* match_cmd = app.add_subcommand("match", "play one match: worldsim, referee and six robot processes");
  legged::launch::add_match_options(*match_cmd, match);
  if (auto code = legged::cli::parse(app, argc, argv)) return *code;
  if (match_cmd->parsed()) return legged::launch::run_match(match);
  return legged::cli::kExitBadInput;
}
