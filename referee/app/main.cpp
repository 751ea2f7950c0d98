// referee: runs a legged-league match's rules over DDS, or with
// --tournament a whole tournament (referee/app/tournament/tournament_referee.h).
#include <CLI/CLI.hpp>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/dds/dds_context.h"
#include "referee/app/referee_node.h"
#include "referee/app/tournament/tournament_referee.h"

namespace {

// The single-match options that mean nothing for a tournament.
legged::Status check_tournament_flags(const CLI::App& app) {
  for (const char* flag : {"--home", "--away", "--result", "--log", "--journal", "--manual", "--gated"}) {
    if (app.count(flag) > 0) {
      return legged::Status::Error("--tournament: " + std::string(flag) + " is for a single match");
    }
  }
  return legged::Status::Ok();
}

}  // namespace

int main(int argc, char** argv) {
  legged::referee::RefereeNodeOptions o;
  legged::referee::TournamentRefereeOptions t;
  std::string match_logs;
  CLI::App app{
      "referee: the game controller of a legged-league match. It reads WorldTruth, decides\n"
      "states, goals and kick-offs, places robots through WorldControl, publishes GameState\n"
      "and RefereeEvents, and writes the result. Usually started by `legged match`.\n"
      "With --tournament FILE it runs a whole tournament: it referees every match on its own\n"
      "domain (--domain-base + slot, --jobs at once), settles knockout draws by a shoot-out,\n"
      "writes the results and tables under --out and publishes TournamentState on --domain.\n"
      "The worlds and robots of its matches are its launcher's (`legged tournament`).",
      "referee"};
  legged::dds::add_process_options(app, o);
  app.add_option("--home", o.home, "home team (plays red)")->capture_default_str();
  app.add_option("--away", o.away, "away team (plays blue)")->capture_default_str();
  app.add_option("--half", o.half_s, "half length in simulated seconds (default: the rules file's, or the tournament's)");
  app.add_option("--rules", o.rules_path, "rules file (default: configs/rules/robocup2000.yaml)");
  app.add_option("--result", o.result_path, "write the result JSON here");
  app.add_option("--log", o.log_path,
                 "write the match log here: FILE.mcap (MCAP, zstd; Foxglove reads it) or FILE.jsonl (JSON lines):\n"
                 "WorldTruth every tick, GameState changes, events, each robot's belief 12.5 times a second\n"
                 "(docs/logs.md)");
  app.add_option("--camera", o.camera_mode,
                 "camera mode of the match (recorded in the result; default blobs, with --tournament image)");
  app.add_option("--journal", o.journal_path,
                 "append every decided tick here (write-ahead), so a restarted referee can --resume");
  app.add_flag("--resume", o.resume,
               "rebuild the state from --journal first (the match goes on where this referee's predecessor died);\n"
               "with --tournament: go on from --out's state.json, finished matches are not replayed");
  app.add_flag("--manual", o.manual, "stay in INITIAL until `legged ref state ready` (or kickoff) starts the game");
  app.add_flag("--gated", o.gated,
               "decide tick T only after a RefereeCommand `gate T` (referee/app/tick_gate.h; `legged scenario`)");
  app.add_option("--tournament", t.tournament_path,
                 "run this tournament (configs/tournaments/*.yaml) instead of one match");
  app.add_option("--jobs", t.jobs, "--tournament: matches played at once")->capture_default_str();
  app.add_option("--out", t.out_dir, "--tournament: output directory (default results/tournament-<name>-seed<N>/)");
  app.add_option("--domain-base", t.domain_base,
                 "--tournament: match slot k plays on domain domain-base + k (default: --domain + 1)");
  app.add_option("--kick-s", t.kick_s, "--tournament: simulated seconds of one penalty kick")->capture_default_str();
  app.add_option("--match-tries", t.match_tries,
                 "--tournament: plays of a match whose referee failed before the tournament gives up")
      ->capture_default_str();
  app.add_option("--match-logs", match_logs, "--tournament: write each match's log as matches/<id>.jsonl or .mcap")
      ->check(CLI::IsMember({"jsonl", "mcap"}));
  if (auto code = legged::cli::parse(app, argc, argv)) return *code;
  if (auto s = legged::dds::resolve_process_options(o); !s.ok()) return legged::cli::fail(s);
  if (auto s = legged::dds::configure_process_security(o, legged::dds::SecurityIdentity::referee()); !s.ok())
    return legged::cli::fail(s);
  if (!t.tournament_path.empty()) {
    if (auto s = check_tournament_flags(app); !s.ok()) return legged::cli::fail(s);
    static_cast<legged::dds::ProcessOptions&>(t) = o;
    if (app.count("--half") > 0) t.half_s = o.half_s;
    if (app.count("--seed") > 0) t.tournament_seed = o.seed;
    if (app.count("--camera") > 0) t.camera_mode = o.camera_mode;
    t.rules_path = o.rules_path;
    t.resume = o.resume;
    if (!match_logs.empty()) t.log_ext = "." + match_logs;
    return legged::referee::run_tournament_referee(t);
  }
  for (const char* flag : {"--jobs", "--out", "--domain-base", "--kick-s", "--match-tries", "--match-logs"}) {
    if (app.count(flag) > 0) return legged::cli::fail(std::string(flag) + ": needs --tournament FILE");
  }
  if (o.rules_path.empty()) o.rules_path = o.config_dir + "/rules/robocup2000.yaml";
  return legged::referee::run_referee_node(o);
}
