// `legged tournament`: plays a whole tournament (configs/tournaments/) as
// real matches over DDS, one `legged match` child process per match.
//
// Draws the pools from the tournament's seed (or --seed), records the
// config's forfeits without playing them, and plays every other match as
// `legged match --quiet` in its own DDS domain (domain_base + slot, one
// slot per concurrent match, --jobs at once). A drawn knockout match goes
// to a penalty shoot-out simulated in process (launch/tournament/
// shootout_kick.h). After every match the state is saved, so --resume goes
// on from there without replaying a finished match.
//
// Each match is supervised by its `legged match` (--restart and
// --max-restarts are passed on, launch/supervisor.h). A match that ends
// aborted (or its launcher fails) is played again from its seed, up to
// --match-tries times in all; the failed try's files are kept as
// matches/<id>.try<K>.json, .log and .logs/. Only when every try failed
// does the tournament stop (exit 1; --resume continues, the match gets
// --match-tries fresh tries).
//
// Output, under --out (default results/tournament-<name>-seed<N>/):
//   state.json                the tournament state (referee/tournament/tournament_json.h)
//   matches/<id>.json         each match's result (`legged match`'s, plus
//                             match_id, stage, tries and any shoot-out); forfeits too
//   matches/<id>.try<K>.*     the result and logs of a failed try K
//   matches/<id>.log, .logs/  the match launcher's output and process logs
//   pools.md, pools.json      the pool tables
//   bracket.md, bracket.json  the knockout bracket (and placings when known)
//   report.md                 all of it in one page
// Exit codes: 0 finished, 1 a match failed or interrupted (the state so far
// is saved; --resume continues), 2 bad input (nothing is played).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "common/dds/security_settings.h"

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
  double kick_s = 15.0;  // simulated seconds per penalty kick (shootout_kick.h)
  bool quiet = false;    // no progress on stderr
  int match_tries = 2;   // plays of a match before the tournament gives up on it
  std::string restart = "on-failure";  // each `legged match --restart`
  int max_restarts = 3;                // each `legged match --max-restarts`
  std::string bin_dir;                 // each `legged match --bin-dir` (empty: its default)
  dds::SecureOptions security;         // each `legged match --secure --keys-dir`, as the tournament runner
};

// Adds the `tournament` subcommand to `app`, bound to `o`; returns it.
CLI::App* add_tournament_command(CLI::App& app, TournamentOptions& o);

// Runs the tournament; returns the exit code.
int run_tournament(TournamentOptions o);

}  // namespace legged::launch
