// referee: runs a legged-league match's rules over DDS.
#include <CLI/CLI.hpp>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/dds/dds_context.h"
#include "referee/app/referee_node.h"

int main(int argc, char** argv) {
  legged::referee::RefereeNodeOptions o;
  CLI::App app{
      "referee: the game controller of a legged-league match. It reads WorldTruth, decides\n"
      "states, goals and kick-offs, places robots through WorldControl, publishes GameState\n"
      "and RefereeEvents, and writes the result. Usually started by `legged match`.",
      "referee"};
  legged::dds::add_process_options(app, o);
  app.add_option("--home", o.home, "home team (plays red)")->capture_default_str();
  app.add_option("--away", o.away, "away team (plays blue)")->capture_default_str();
  app.add_option("--half", o.half_s, "half length in simulated seconds (default: the rules file's)");
  app.add_option("--rules", o.rules_path, "rules file (default: configs/rules/robocup2000.yaml)");
  app.add_option("--result", o.result_path, "write the result JSON here");
  app.add_option("--log", o.log_path, "write WorldTruth and GameState changes as JSON lines here");
  app.add_option("--camera", o.camera_mode, "camera mode of the match (recorded in the result)");
  app.add_option("--journal", o.journal_path,
                 "append every decided tick here (write-ahead), so a restarted referee can --resume");
  app.add_flag("--resume", o.resume,
               "rebuild the state from --journal first (the match goes on where this referee's predecessor died)");
  app.add_flag("--manual", o.manual, "stay in INITIAL until `legged ref state ready` (or kickoff) starts the game");
  app.add_flag("--gated", o.gated,
               "decide tick T only after a RefereeCommand `gate T` (referee/app/tick_gate.h; `legged scenario`)");
  if (auto code = legged::cli::parse(app, argc, argv)) return *code;
  if (auto s = legged::dds::resolve_process_options(o); !s.ok()) return legged::cli::fail(s);
  if (auto s = legged::dds::configure_process_security(o, legged::dds::SecurityIdentity::referee()); !s.ok())
    return legged::cli::fail(s);
  if (o.rules_path.empty()) o.rules_path = o.config_dir + "/rules/robocup2000.yaml";
  return legged::referee::run_referee_node(o);
}
