// The processes of a match, started and stopped as one group.
//
// Each child is fork/exec'd with PR_SET_PDEATHSIG(SIGTERM), so it gets
// SIGTERM even if the launcher is killed with SIGKILL: no child outlives
// the launcher. stop_all() sends SIGTERM (and SIGCONT, so a stopped child
// can act on it), waits a grace period, then SIGKILL, and reaps every
// child. The destructor stops what still runs.
//
// A name may be spawned again after its child ended (a restart): every
// incarnation stays in children(), newest last; signal() and running()
// address the one that runs.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "common/core/status.h"

namespace legged::launch {

struct ChildProcess {
  std::string name;          // e.g. "robot red-2"
  pid_t pid = -1;
  bool running = false;
  int exit_code = -1;        // valid once !running; 128+signal if killed
  int term_signal = 0;       // valid once !running: the signal that killed it, 0 if it exited
  std::string log_path;      // where its output goes; empty: inherited
};

class ChildProcesses {
 public:
  ChildProcesses() = default;
  ~ChildProcesses();
  ChildProcesses(const ChildProcesses&) = delete;
  ChildProcesses& operator=(const ChildProcesses&) = delete;

  // Starts `argv[0]` with `argv`; stdout/stderr are inherited, or sent to
  // `log_path` when not empty (truncated, or appended to when `append`).
  // Between fork and exec the child calls only async-signal-safe functions
  // (the launcher has DDS threads by then).
  Status spawn(const std::string& name, const std::vector<std::string>& argv, const std::string& log_path = "",
               bool append = false);

  // Reaps children that have exited; returns the ones that exited now.
  std::vector<ChildProcess> poll();
  // Waits up to `timeout` for all children to exit by themselves.
  bool wait_all(std::chrono::milliseconds timeout);
  void stop_all(std::chrono::milliseconds grace = std::chrono::milliseconds(3000));

  // Sends `sig` to the running child called `name`; false if none runs.
  bool signal(const std::string& name, int sig);
  bool running(const std::string& name) const;

  const std::vector<ChildProcess>& children() const { return children_; }
  bool any_running() const;

 private:
  std::vector<ChildProcess> children_;
};

// Directory holding this executable (the other binaries sit beside it).
std::string executable_dir();

}  // namespace legged::launch
