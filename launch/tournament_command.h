// `legged tournament`: plays a whole tournament (configs/tournaments/) as
// real matches over DDS. The tournament itself is the referee's: this
// command starts `referee --tournament` (referee/app/tournament/
// tournament_referee.h), which holds the state machine, referees every
// match in its own threads on the match's own domain and publishes
// TournamentState on the tournament's domain. For each match that state
// schedules, this command starts the match's worldsim and six robots on
// that match's domain and supervises them as `legged match` does
// (launch/tournament/fixture_processes.h); it shows the progress it reads
// from TournamentState.
//
// Domains: match slot k plays on domain-base + k (k < jobs), the
// tournament's state is on --tournament-domain (default domain-base + jobs).
// A match whose world or robots cannot be kept alive is played again by the
// referee from its seed, up to --match-tries plays in all; the failed try's
// files are kept as matches/<id>.try<K>.*. When every try failed, or the
// referee fails, the tournament stops (exit 1; --resume continues).
//
// Output, under --out (default results/tournament-<name>-seed<N>/), written
// by the referee (referee/app/tournament/tournament_files.h):
//   state.json                the tournament state (referee/tournament/tournament_json.h)
//   matches/<id>.json         each match's result (the referee's, plus match_id,
//                             stage, tries, domain and any shoot-out); forfeits too
//   matches/<id>.logs/        the match's process logs, and supervision.json
//                             (this command's record of its processes and restarts)
//   matches/<id>.jsonl|.mcap  the match's log, with --match-logs
//   matches/<id>.try<K>.*     the result and logs of a failed try K
//   pools.md, pools.json      the pool tables
//   bracket.md, bracket.json  the knockout bracket (and placings when known)
//   report.md                 all of it in one page
//   referee.log               the tournament referee's output
// --view serves the tournament's page (launch/tournament/tournament_page.h:
// tables, bracket, live scores, a replay of every finished match; the
// match logs are then written as .mcap unless --match-logs says otherwise)
// and keeps serving it after the tournament until Ctrl-C.
// Exit codes: 0 finished, 1 a match failed or interrupted (the state so far
// is saved; --resume continues), 2 bad input (nothing is played).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "common/dds/security_settings.h"
#include "launch/view/view_options.h"

namespace CLI {
class App;
}

namespace legged::launch {

struct TournamentOptions {
  std::string tournament_path;   // default <config-dir>/tournaments/robocup2000.yaml
  int jobs = 1;                  // matches played at once
  std::optional<double> half_s;  // default: the tournament's half_s
  std::optional<uint64_t> seed;  // default: the tournament's seed
  std::string out_dir;
  bool resume = false;
  int domain_base = -1;  // -1: picked from the process id
  std::string config_dir;
  std::string dds_profile;
  int tournament_domain = -1;  // -1: domain_base + jobs
  std::string camera = "image";  // every match's camera mode (`legged match --camera`'s default)
  std::string match_logs;        // "", "jsonl" or "mcap": the referee writes matches/<id>.<ext>
  double kick_s = 15.0;  // simulated seconds per penalty kick (referee/app/tournament/shootout_kick.h)
  bool quiet = false;    // no progress on stderr
  int match_tries = 2;   // plays of a match before the tournament gives up on it
  std::string restart = "on-failure";  // each match's world and robots, as `legged match --restart`
  int max_restarts = 3;                // as `legged match --max-restarts`
  std::string bin_dir;                 // referee, worldsim and robot from here (empty: beside legged)
  dds::SecureOptions security;         // every process's --secure --keys-dir; this one as the tournament runner
  bool view = false;                   // --view: serve the tournament's page (launch/tournament/tournament_page.h)
  view::ViewServeOptions view_serve;   // --view-bind, --view-port
};

// Adds the `tournament` subcommand to `app`, bound to `o`; returns it.
void add_tournament_options(CLI::App& sub, TournamentOptions& o);

// Runs the tournament; returns the exit code.
int run_tournament(TournamentOptions o);

}  // namespace legged::launch
