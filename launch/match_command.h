// `legged match`: plays one match as separate processes over DDS.
//
// Starts worldsim, the referee and six robot processes on a fresh domain
// (from --bin-dir, default the directory of `legged`), shows one progress
// line, and supervises them (launch/supervisor.h): a process that fails
// before the final whistle is restarted (--restart, --max-restarts,
// --restart-backoff-ms; worldsim and the referee with --resume from their
// journals in the logs directory, a robot with --incarnation K, its loss
// told to the referee), and one that cannot be brought back aborts the
// match. --kill, --freeze and --chaos inject faults (fault_schedule.h).
//
// The result JSON (match_result.h) is written atomically in every outcome:
// at the final whistle (status "finished"), and when the match cannot go on
// or is interrupted (Ctrl-C, SIGTERM: status "aborted", "aborted_reason",
// "failed_process", the score and events so far); it lists every loss and
// return ("restarts") and every fault ("faults"). The journals are removed
// after a finished match unless --keep-journals. Children die with the
// launcher even if it is killed (see child_processes.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/dds/security_settings.h"
#include "engine/in_process_match.h"
#include "launch/supervisor.h"
#include "launch/view/view_options.h"

namespace CLI {
class App;
}

namespace legged::launch {

class MatchDriver;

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
  // Supervision (restart_policy.h) and faults (fault_schedule.h).
  std::string restart = "on-failure";   // on-failure | never
  int max_restarts = 3;                 // per process per match
  int fresh_starts = 2;                 // a start failed before tick 0 is done again at most this often
  int restart_backoff_ms = 100;         // doubled per restart of the same process
  int peer_timeout_s = 30;              // every process's --peer-timeout-s
  std::string bin_dir;                  // worldsim, referee, robot; default: beside `legged`
  std::vector<std::string> kills;       // NAME@TICK
  std::vector<std::string> freezes;     // NAME@TICK:MS
  std::string chaos;                    // SEED[:N]
  bool keep_journals = false;
  // Drives the running match (match_driver.h; not owned); the referee then runs --gated.
  MatchDriver* driver = nullptr;
  dds::SecureOptions security;          // --secure, --keys-dir: passed to every process
  std::string identity = "operator";    // --identity: the launcher's own keys (operator or tournament)
  bool in_process = false;              // one process, the lockstep engine (in_process_match.h)
  engine::OrderSource in_process_orders;  // in process: the operator's orders (a scenario's actions)
  bool view = false;                    // --view: serve the live view (launch/view/live_view.h)
  view::ViewServeOptions view_serve;    // --view-bind, --view-port
};

// Adds the `match` subcommand's options to `sub`, bound to `o`.
void add_match_options(CLI::App& sub, MatchOptions& o);

// The eight processes of a match, in start order (worldsim, referee, the
// six robots), with their arguments: the referee writes `referee_result`,
// logs, journals and timings go under `logs_dir`. `o` is validated.
std::vector<SupervisedProcess> match_processes(const MatchOptions& o, const std::string& referee_result,
                                               const std::string& logs_dir);

// Runs the match; returns the exit code (0 finished, 1 aborted or a
// process ended with an error, 2 bad input: nothing is started).
int run_match(MatchOptions o);

}  // namespace legged::launch
