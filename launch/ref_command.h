// `legged ref`: injects one referee command into a running match.
//
// Joins the match's DDS domain (the default loopback profile), publishes a
// RefereeCommand with a fresh unique id (or --id), and waits for the
// referee's RefereeEvent with that id. The command is resent every second
// until answered: the referee applies an id once and answers a resend with
// the original answer (referee/rules/referee_core.h).
//
// Commands (checked here before anything is sent; <team> is red, blue or a
// team config name, <player> 1..3):
//   pause | resume | status | dropball
//   goal <team> | kickoff <team>
//   penalize <team> <player> [--reason R] | unpenalize <team> <player>
//   state initial|ready|set|playing|finished
//   place ball X_M Y_M | place <team> <player> X_M Y_M HEADING_RAD (field
//   frame; the referee rejects a point off the field or a penalised robot)
//
// Output: one line "applied: <detail> (tick T)" or "rejected: <reason> (tick
// T)"; for `status` also the latest GameState in readable form; --json adds
// one JSON object as the last line ({"command_id","verb","type","applied",
// "detail","tick","robots"} and for status "game").
// Exit codes: 0 applied; 1 rejected, or no answer within --timeout-s
// ("error: ref: no referee answered within S s"); 2 bad arguments.
#pragma once

#include <string>
#include <vector>

#include "common/dds/security_settings.h"

namespace CLI {
class App;
}

namespace legged::launch {

struct RefOptions {
  int domain_id = 0;
  double timeout_s = 5.0;
  bool json = false;
  std::string command_id;  // empty: a fresh unique one
  std::string config_dir;
  std::string dds_profile;
  std::string verb;
  std::vector<std::string> args;
  std::string reason;
  dds::SecureOptions security;     // --secure, --keys-dir
  std::string identity = "operator";  // --identity: whose keys (security_identity.h)
};

// Adds the `ref` subcommand to `app`, bound to `o`; returns it.
void add_ref_options(CLI::App& sub, RefOptions& o);

// Checks a command's verb and arguments; empty when they are well formed,
// else what is wrong.
std::string check_ref_arguments(const RefOptions& o);

// Sends the command and waits for its answer; returns the exit code.
int run_ref(RefOptions o);

}  // namespace legged::launch
