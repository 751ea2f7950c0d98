// The supervisor's restart rule, pure so it is tested
// directly: whether a child that failed (exit code != 0, or a signal) before
// the final whistle is started again, and after how long.
//
//   on-failure (default): restarted while it has had fewer than
//                         max_restarts restarts this match; the k-th restart
//                         (k = 1, 2, ...) waits backoff_ms * 2^(k-1), capped
//                         at kMaxBackoffMs
//   never:                never restarted: the match is aborted
//
// A child that exits 0 has ended by itself (a robot at FINISHED, the world
// at the referee's END) and is never restarted.
#pragma once

#include <string>

#include "common/core/status.h"

namespace legged::launch {

enum class RestartMode { kOnFailure, kNever };

constexpr int kMaxRestartsLimit = 100;
constexpr int kMaxBackoffMs = 10'000;

struct RestartPolicy {
  RestartMode mode = RestartMode::kOnFailure;
  int max_restarts = 3;    // per process per match, 0..kMaxRestartsLimit
  int backoff_ms = 100;    // first restart's delay, 0..kMaxBackoffMs
};

struct RestartDecision {
  bool restart = false;
  int delay_ms = 0;        // when restart
  std::string why_not;     // when !restart, e.g. "restart limit 3 reached"
};

// "on-failure" | "never"; anything else is an error naming --restart.
Expected<RestartMode> parse_restart_mode(const std::string& text);
const char* restart_mode_name(RestartMode m);
Status check_restart_policy(const RestartPolicy& p);  // --max-restarts, --restart-backoff-ms

// `restarts_so_far`: how many times this process was restarted already.
RestartDecision decide_restart(const RestartPolicy& p, int restarts_so_far);

// How a child ended, in words: "exited with code 3", "killed by signal 9
// (SIGKILL)". `term_signal` 0 means it exited with `exit_code`.
std::string describe_exit(int exit_code, int term_signal);
// "SIGKILL", "SIGSEGV", ...; "SIG<n>" for one without a name here.
std::string signal_name(int sig);

}  // namespace legged::launch
