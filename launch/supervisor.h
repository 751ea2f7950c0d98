// The supervisor of a match's processes (DESIGN section 11, "a
// supervisor, not a kill switch"; docs/reliability.md). `legged match` calls
// step() every ~20 ms between monitor polls; it never blocks.
//
// What one step does:
// - reaps children. The referee exiting 0 ends the match (kRefereeDone).
//   Any other exit 0 is a process that ended by itself (a robot at
//   FINISHED, the world at END) and is left alone. A child that failed
//   (exit code != 0, or a signal) is a loss: it is recorded (RestartRecord,
//   with the newest GameState tick seen) and, as restart_policy.h decides,
//   started again after its back-off, or the match is aborted (kAborted,
//   with the reason and the failed process).
// - restarts what is due: the same argv plus `restart_args` (worldsim and
//   referee: --resume, they rebuild their state from their journals), and
//   `--incarnation K` (K = its restarts so far). Its log is appended to,
//   after a marker line.
// - tells the referee of a lost robot at once: RefereeCommand `robot_lost`
//   [team, player] with reason e.g. "killed by signal 9 (SIGKILL)" and id
//   "supervisor/<robot>/<K>" (K: the restart it caused), resent every
//   `lost_resend` until the referee answers (it may be restarting itself;
//   it applies an id once). A robot that dies again before it returned is
//   still lost: no new report. The referee's "robot_returned" event for
//   that robot is recorded as the return of its newest loss.
// - fires the faults (fault_schedule.h) whose tick the newest GameState has
//   reached, on the running incarnation of their process (a fault whose
//   process is down waits for its restart); a freeze is continued (SIGCONT)
//   after its milliseconds.
// - watchdog: no new GameState tick for `stall_limit` (while nothing is
//   frozen or waiting to restart) aborts the match: never a silent hang.
// - a start that fails: a process failing before any GameState of tick 0
//   or later was seen (the world gives up when not every process answered
//   its start handshake in time; a robot or the referee when the world
//   never came) is not restarted as a reboot. Nothing has been decided
//   before tick 0, so every process is stopped and the whole match is
//   started again from nothing, as the first time (FreshStartRecord), at
//   most `max_fresh_starts` times; the match is then the seed's, as if the
//   first start had worked. Not for bad input (exit 2: it fails the same
//   way again) nor with --restart never. Other failures, and those after,
//   are losses as above.
//
// After kRefereeDone or kAborted, step() does nothing more; finish() or
// ChildProcesses::stop_all() ends the rest.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "launch/child_processes.h"
#include "launch/fault_schedule.h"
#include "launch/match_monitor.h"
#include "launch/match_result.h"
#include "launch/restart_policy.h"

namespace legged::launch {

struct SupervisedProcess {
  std::string name;                       // fault_schedule.h's: worldsim, referee, red-1 ...
  std::string label;                      // the ChildProcesses name: "worldsim", "referee", "robot red-1"
  std::vector<std::string> argv;          // the first start
  std::vector<std::string> restart_args;  // appended from the first restart on
  std::string log_path;
  bool robot = false;                     // losses are told to the referee
  std::string team;                       // robots: "red" | "blue"
  int player = 0;                         // robots: 1..3
};

struct SupervisorOptions {
  RestartPolicy policy;
  std::chrono::milliseconds lost_resend{500};
  std::chrono::milliseconds stall_limit{90'000};
  int max_fresh_starts = 2;
};

class Supervisor {
 public:
  enum class State { kPlaying, kRefereeDone, kAborted };
  using Clock = std::chrono::steady_clock;

  Supervisor(ChildProcesses& procs, MatchMonitor& monitor, SupervisorOptions options,
             std::vector<SupervisedProcess> processes, std::vector<Fault> faults, Clock::time_point match_start);

  // Starts every process once, in the given order.
  Status start_all();
  State step();
  // Adds a fault that fires at the next step() (its tick is set to the
  // newest GameState tick seen; a scenario's kill or stop action), recorded
  // in faults() like the others.
  void inject(Fault f);
  // Ends the match as aborted now (e.g. "interrupted"); `failed` may be empty.
  void abort(const std::string& reason, const std::string& failed);
  // After the final whistle: continues frozen processes, drops pending
  // restarts, waits up to `timeout` for every process to end by itself.
  bool finish(std::chrono::milliseconds timeout);

  State state() const { return state_; }
  const std::string& aborted_reason() const { return aborted_reason_; }
  const std::string& failed_process() const { return failed_process_; }
  // The end of the failed process's log, indented (empty when none).
  const std::string& failed_log_tail() const { return failed_log_tail_; }
  const std::vector<RestartRecord>& restarts() const { return restarts_; }
  const std::vector<FaultRecord>& faults() const { return faults_; }
  const std::vector<FreshStartRecord>& fresh_starts() const { return fresh_starts_; }
  // One per process, its last incarnation.
  std::vector<ProcessRecord> processes() const;
  // True when every process that ran at the final whistle exited 0 (a
  // loss already recorded in restarts() does not count against it).
  bool all_ended_cleanly() const;

 private:
  struct Slot {
    SupervisedProcess spec;
    int restarts = 0;
    std::optional<Clock::time_point> restart_at;  // a restart is due then
    std::optional<size_t> pending_record;         // its RestartRecord
    bool lost_at_end = false;                     // its last incarnation's death is recorded
    std::optional<size_t> open_loss;              // robots: the lost_ report not yet followed by a return
  };
  struct LostReport {
    size_t record = 0;  // index into restarts_
    int wire = 0;
    std::string team, player, reason;
    std::optional<Clock::time_point> last_sent;
    bool answered = false;
  };

  Slot* slot_of_label(const std::string& label);
  double wall_s(Clock::time_point t) const;
  void on_death(Slot& s, const ChildProcess& c, Clock::time_point now);
  // A failure before tick 0 that a fresh start answers.
  bool failed_start(const ChildProcess& c) const;
  void start_afresh(const Slot& s, const ChildProcess& c, Clock::time_point now);
  void restart_due(Clock::time_point now);
  void report_losses(Clock::time_point now);
  void scan_events(Clock::time_point now);
  void fire_faults(Clock::time_point now);
  void watch_progress(Clock::time_point now);
  void continue_frozen(Clock::time_point now, bool all);

  ChildProcesses& procs_;
  MatchMonitor& monitor_;
  SupervisorOptions o_;
  std::vector<Slot> slots_;
  std::vector<FaultRecord> faults_;
  std::vector<std::optional<Clock::time_point>> continue_at_;  // per fault: a freeze to continue then
  std::vector<RestartRecord> restarts_;
  std::vector<FreshStartRecord> fresh_starts_;
  std::vector<LostReport> lost_;
  size_t events_seen_ = 0;
  Clock::time_point start_;
  State state_ = State::kPlaying;
  std::string aborted_reason_, failed_process_, failed_log_tail_;
  int64_t progress_tick_ = -2;
  Clock::time_point progress_at_;
};

// The last `max_lines` lines of a file, each indented by four spaces.
std::string tail_of(const std::string& path, size_t max_lines);

}  // namespace legged::launch
