#include "launch/restart_policy.h"

#include <csignal>

namespace legged::launch {

Expected<RestartMode> parse_restart_mode(const std::string& text) {
  if (text == "on-failure") return RestartMode::kOnFailure;
  if (text == "never") return RestartMode::kNever;
  return Status::Error("--restart: '" + text + "' must be on-failure or never");
}

const char* restart_mode_name(RestartMode m) { return m == RestartMode::kOnFailure ? "on-failure" : "never"; }

Status check_restart_policy(const RestartPolicy& p) {
  if (p.max_restarts < 0 || p.max_restarts > kMaxRestartsLimit) {
    return Status::Error("--max-restarts: " + std::to_string(p.max_restarts) + " must be 0.." +
                         std::to_string(kMaxRestartsLimit));
  }
  if (p.backoff_ms < 0 || p.backoff_ms > kMaxBackoffMs) {
    return Status::Error("--restart-backoff-ms: " + std::to_string(p.backoff_ms) + " must be 0.." +
                         std::to_string(kMaxBackoffMs));
  }
  return Status::Ok();
}

RestartDecision decide_restart(const RestartPolicy& p, int restarts_so_far) {
  RestartDecision d;
  if (p.mode == RestartMode::kNever) {
    d.why_not = "--restart never";
    return d;
  }
  if (restarts_so_far >= p.max_restarts) {
    d.why_not = "restart limit " + std::to_string(p.max_restarts) + " reached";
    return d;
  }
  d.restart = true;
  long long delay = p.backoff_ms;
  for (int i = 0; i < restarts_so_far && delay < kMaxBackoffMs; ++i) delay *= 2;
  d.delay_ms = static_cast<int>(delay < kMaxBackoffMs ? delay : kMaxBackoffMs);
  return d;
}

std::string signal_name(int sig) {
  switch (sig) {
    case SIGHUP: return "SIGHUP";
    case SIGINT: return "SIGINT";
    case SIGQUIT: return "SIGQUIT";
    case SIGILL: return "SIGILL";
    case SIGTRAP: return "SIGTRAP";
    case SIGABRT: return "SIGABRT";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGKILL: return "SIGKILL";
    case SIGUSR1: return "SIGUSR1";
    case SIGSEGV: return "SIGSEGV";
    case SIGUSR2: return "SIGUSR2";
    case SIGPIPE: return "SIGPIPE";
    case SIGALRM: return "SIGALRM";
    case SIGTERM: return "SIGTERM";
    case SIGXCPU: return "SIGXCPU";
    case SIGXFSZ: return "SIGXFSZ";
    case SIGSYS: return "SIGSYS";
    default: return "SIG" + std::to_string(sig);
  }
}

std::string describe_exit(int exit_code, int term_signal) {
  if (term_signal != 0) return "killed by signal " + std::to_string(term_signal) + " (" + signal_name(term_signal) + ")";
  return "exited with code " + std::to_string(exit_code);
}

}  // namespace legged::launch
