// `legged match`: plays one match as separate processes over DDS.
//
// Starts worldsim, the referee and six robot processes on a fresh domain,
// shows one progress line, and when the referee has finished writes the
// result JSON (the referee's result plus the processes and their exit
// codes) and prints the score and the result's path. Ctrl-C, or any child
// dying early, stops every process; children die with the launcher even if
// it is killed (see child_processes.h).
#pragma once

#include <cstdint>
#include <string>

namespace CLI {
class App;
}

namespace legged::launch {

struct MatchOptions {
  std::string home = "unsw";
  std::string away = "cmu";
  double half_s = 600.0;
  uint64_t seed = 1;
  std::string camera = "image";
  bool realtime = false;
  std::string legs = "on";   // worldsim --legs: on (bodies moved by leg frames) or off
  std::string result_path;   // default results/match-<home>-<away>-seed<N>.json
  std::string log_path;
  int domain_id = -1;        // -1: pick one from the process id
  std::string config_dir;
  std::string dds_profile;
  int tick_timeout_ms = 2000;
  bool quiet = false;
  bool manual = false;       // the referee waits in INITIAL for `legged ref` commands
  std::string teamcomm = "on";   // robot --teamcomm for both teams ...
  std::string teamcomm_home;     // ... unless set per team here ("on"/"off")
  std::string teamcomm_away;
};

// Adds the `match` subcommand's options to `sub`, bound to `o`.
void add_match_options(CLI::App& sub, MatchOptions& o);

// Runs the match; returns the exit code (0 finished, 1 failed, 2 bad input).
int run_match(MatchOptions o);

}  // namespace legged::launch
