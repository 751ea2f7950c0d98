#include "launch/supervisor.h"

#include <signal.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "common/cli/cli_support.h"

namespace legged::launch {

using std::chrono::milliseconds;

std::string tail_of(const std::string& path, size_t max_lines) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
    if (lines.size() > max_lines) lines.erase(lines.begin());
  }
  std::string out;
  for (const auto& l : lines) out += "    " + l + "\n";
  return out;
}

Supervisor::Supervisor(ChildProcesses& procs, MatchMonitor& monitor, SupervisorOptions options,
                       std::vector<SupervisedProcess> processes, std::vector<Fault> faults,
                       Clock::time_point match_start)
    : procs_(procs), monitor_(monitor), o_(options), start_(match_start), progress_at_(match_start) {
  for (auto& p : processes) {
    Slot s;
    s.spec = std::move(p);
    slots_.push_back(std::move(s));
  }
  for (const Fault& f : faults) {
    FaultRecord r;
    r.fault = f;
    faults_.push_back(r);
  }
  continue_at_.resize(faults_.size());
}

void Supervisor::inject(Fault f) {
  f.tick = monitor_.latest().tick;  // reached already: fires at the next step()
  FaultRecord r;
  r.fault = std::move(f);
  faults_.push_back(r);
  continue_at_.emplace_back();
}

Status Supervisor::start_all() {
  for (const Slot& s : slots_) {
    if (Status st = procs_.spawn(s.spec.label, s.spec.argv, s.spec.log_path); !st.ok()) return st;
  }
  return Status::Ok();
}

Supervisor::Slot* Supervisor::slot_of_label(const std::string& label) {
  for (Slot& s : slots_) {
    if (s.spec.label == label) return &s;
  }
  return nullptr;
}

double Supervisor::wall_s(Clock::time_point t) const { return std::chrono::duration<double>(t - start_).count(); }

void Supervisor::abort(const std::string& reason, const std::string& failed) {
  if (state_ != State::kPlaying) return;
  state_ = State::kAborted;
  aborted_reason_ = reason;
  failed_process_ = failed;
}

Supervisor::State Supervisor::step() {
  if (state_ != State::kPlaying) return state_;
  const auto now = Clock::now();
  for (const ChildProcess& c : procs_.poll()) {
    Slot* s = slot_of_label(c.name);
    if (!s) continue;
    const bool clean = c.exit_code == 0 && c.term_signal == 0;
    if (clean && s->spec.name == "referee") {
      state_ = State::kRefereeDone;
      continue;
    }
    if (clean) continue;  // ended by itself
    if (failed_start(c)) {
      start_afresh(*s, c, now);
      break;  // every child was stopped and started again: the rest of this poll is of the old ones
    }
    on_death(*s, c, now);
  }
  if (state_ != State::kPlaying) return state_;
  scan_events(now);
  restart_due(now);
  report_losses(now);
  fire_faults(now);
  continue_frozen(now, false);
  watch_progress(now);
  return state_;
}

bool Supervisor::failed_start(const ChildProcess& c) const {
  // Bad input (exit 2) fails the same way every time; --restart never restarts nothing.
  const bool bad_input = c.term_signal == 0 && c.exit_code == cli::kExitBadInput;
  return state_ == State::kPlaying && monitor_.latest().tick < 0 && !bad_input &&
         o_.policy.mode != RestartMode::kNever && static_cast<int>(fresh_starts_.size()) < o_.max_fresh_starts;
}

void Supervisor::start_afresh(const Slot& s, const ChildProcess& c, Clock::time_point now) {
  FreshStartRecord r;
  r.process = s.spec.label;
  r.how = describe_exit(c.exit_code, c.term_signal);
  r.wall_s = wall_s(now);
  fresh_starts_.push_back(r);
  monitor_.note("match: " + r.process + " " + r.how + " before tick 0: the start failed; stopping every process " +
                "and starting the match again from nothing (fresh start " + std::to_string(fresh_starts_.size()) +
                " of at most " + std::to_string(o_.max_fresh_starts) + ")");
  procs_.stop_all();
  for (Slot& x : slots_) {
    x.restarts = 0;
    x.restart_at.reset();
    x.pending_record.reset();
    x.lost_at_end = false;
    x.open_loss.reset();
    if (!x.spec.log_path.empty()) {
      std::ofstream log(x.spec.log_path, std::ios::app);
      log << "=== legged match: fresh start " << fresh_starts_.size() << " (" << r.process << " " << r.how
          << " before tick 0) ===\n";
    }
  }
  restarts_.clear();
  lost_.clear();
  progress_tick_ = -2;
  progress_at_ = now;
  for (const Slot& x : slots_) {
    if (Status st = procs_.spawn(x.spec.label, x.spec.argv, x.spec.log_path, true); !st.ok()) {
      abort(x.spec.label + ": fresh start failed: " + st.message(), x.spec.label);
      return;
    }
  }
}

void Supervisor::on_death(Slot& s, const ChildProcess& c, Clock::time_point now) {
  RestartRecord r;
  r.process = s.spec.label;
  r.tick = monitor_.latest().tick;
  r.exit_code = c.exit_code;
  r.term_signal = c.term_signal;
  r.wall_s = wall_s(now);
  const std::string how = describe_exit(c.exit_code, c.term_signal);
  s.lost_at_end = true;
  if (state_ != State::kPlaying) {
    // In the same round as the final whistle or an abort: nothing to restart.
    r.why_not = "the match had ended";
    restarts_.push_back(r);
    return;
  }
  const RestartDecision d = decide_restart(o_.policy, s.restarts);
  if (!d.restart) {
    r.why_not = d.why_not;
    restarts_.push_back(r);
    abort(s.spec.label + " " + how + " at tick " + std::to_string(r.tick) + "; not restarted: " + d.why_not,
          s.spec.label);
    const std::string tail = c.log_path.empty() ? "" : tail_of(c.log_path, 8);
    if (!tail.empty()) failed_log_tail_ = "the end of its log " + c.log_path + ":\n" + tail;
    monitor_.note("match: " + s.spec.label + " " + how + " at tick " + std::to_string(r.tick) + "; " + d.why_not +
                  ": the match is aborted");
    return;
  }
  r.restarted = true;
  r.incarnation = s.restarts + 1;
  r.backoff_ms = d.delay_ms;
  s.restart_at = now + milliseconds(d.delay_ms);
  s.pending_record = restarts_.size();
  if (s.spec.robot) {
    if (s.open_loss) {
      // Still lost to the referee (its restart never answered): the same report stands.
      r.lost_command_id = restarts_[lost_[*s.open_loss].record].lost_command_id;
      r.lost_answered = lost_[*s.open_loss].answered;
    } else {
      r.lost_command_id = "supervisor/" + s.spec.name + "/" + std::to_string(r.incarnation);
      LostReport l;
      l.record = restarts_.size();
      l.wire = (s.spec.team == "red" ? 0 : 3) + s.spec.player - 1;
      l.team = s.spec.team;
      l.player = std::to_string(s.spec.player);
      l.reason = how;
      s.open_loss = lost_.size();
      lost_.push_back(l);
    }
  }
  restarts_.push_back(r);
  monitor_.note("match: " + s.spec.label + " " + how + " at tick " + std::to_string(r.tick) + "; restart " +
                std::to_string(r.incarnation) + " of at most " + std::to_string(o_.policy.max_restarts) + " in " +
                std::to_string(d.delay_ms) + " ms");
  report_losses(now);  // right away, if the referee is there to hear it
}

void Supervisor::restart_due(Clock::time_point now) {
  for (Slot& s : slots_) {
    if (!s.restart_at || now < *s.restart_at) continue;
    s.restart_at.reset();
    ++s.restarts;
    std::vector<std::string> argv = s.spec.argv;
    for (const auto& a : s.spec.restart_args) argv.push_back(a);
    // Every restart says which one it is: a robot starts as a rebooted one,
    // and each process takes a DDS participant id its dead predecessor
    // did not hold (dds_context.h, restart_participant_id).
    argv.push_back("--incarnation");
    argv.push_back(std::to_string(s.restarts));
    if (!s.spec.log_path.empty()) {
      std::ofstream log(s.spec.log_path, std::ios::app);
      log << "=== legged match: restart " << s.restarts << " of " << s.spec.name << " at tick "
          << monitor_.latest().tick << " ===\n";
    }
    if (Status st = procs_.spawn(s.spec.label, argv, s.spec.log_path, true); !st.ok()) {
      abort(s.spec.label + ": restart failed: " + st.message(), s.spec.label);
      return;
    }
    s.lost_at_end = false;
    if (s.pending_record) restarts_[*s.pending_record].restarted_wall_s = wall_s(now);
    s.pending_record.reset();
  }
}

void Supervisor::report_losses(Clock::time_point now) {
  for (LostReport& l : lost_) {
    if (l.answered) continue;
    if (l.last_sent && now - *l.last_sent < o_.lost_resend) continue;
    const RestartRecord& r = restarts_[l.record];
    if (monitor_.send_command(r.lost_command_id, "robot_lost", {l.team, l.player}, l.reason)) l.last_sent = now;
  }
}

void Supervisor::scan_events(Clock::time_point now) {
  const std::vector<SeenEvent>& events = monitor_.events();
  for (; events_seen_ < events.size(); ++events_seen_) {
    const SeenEvent& e = events[events_seen_];
    if (!e.command_id.empty()) {
      for (LostReport& l : lost_) {
        RestartRecord& r = restarts_[l.record];
        if (!l.answered && e.command_id == r.lost_command_id) {
          l.answered = true;
          for (RestartRecord& x : restarts_) {
            if (x.lost_command_id == r.lost_command_id) x.lost_answered = true;
          }
          if (!e.accepted) monitor_.note("match: the referee rejected " + r.lost_command_id + ": " + e.detail);
        }
      }
      continue;
    }
    if (e.type != RefereeEventType::kRobotReturned) continue;
    for (Slot& s : slots_) {
      if (!s.open_loss) continue;
      const LostReport& l = lost_[*s.open_loss];
      // A resumed referee may publish an earlier return again: only one after this loss counts.
      if (e.tick < restarts_[l.record].tick || std::find(e.robots.begin(), e.robots.end(), l.wire) == e.robots.end()) {
        continue;
      }
      s.open_loss.reset();
      for (auto it = restarts_.rbegin(); it != restarts_.rend(); ++it) {
        if (it->process != s.spec.label) continue;
        it->returned_tick = e.tick;  // the newest loss of that robot
        it->returned_wall_s = wall_s(now);
        it->answered_after_s = wall_s(now) - it->wall_s;
        break;
      }
    }
  }
}

void Supervisor::fire_faults(Clock::time_point now) {
  const int64_t tick = monitor_.latest().tick;
  for (FaultRecord& f : faults_) {
    if (f.at_tick_seen || tick < f.fault.tick) continue;
    const Slot* s = nullptr;
    for (const Slot& x : slots_) {
      if (x.spec.name == f.fault.process) s = &x;
    }
    if (!s || s->restart_at || !procs_.running(s->spec.label)) continue;  // down: wait for its restart
    const bool kill = f.fault.kind == FaultKind::kKill;
    if (!procs_.signal(s->spec.label, kill ? SIGKILL : SIGSTOP)) continue;
    f.at_tick_seen = tick;
    f.wall_s = wall_s(now);
    if (!kill) continue_at_[&f - faults_.data()] = now + milliseconds(f.fault.freeze_ms);
    std::ostringstream what;
    what << "match: " << f.fault.origin << ": " << (kill ? "SIGKILL to " : "SIGSTOP to ") << s->spec.label
         << " at tick " << tick;
    if (!kill) what << " for " << f.fault.freeze_ms << " ms";
    monitor_.note(what.str());
  }
}

void Supervisor::continue_frozen(Clock::time_point now, bool all) {
  for (size_t i = 0; i < faults_.size(); ++i) {
    if (!continue_at_[i] || (!all && now < *continue_at_[i])) continue;
    continue_at_[i].reset();
    for (const Slot& s : slots_) {
      if (s.spec.name == faults_[i].fault.process) procs_.signal(s.spec.label, SIGCONT);
    }
    faults_[i].continued_wall_s = wall_s(now);
  }
}

void Supervisor::watch_progress(Clock::time_point now) {
  const int64_t tick = monitor_.latest().tick;
  bool excused = false;
  for (const auto& c : continue_at_) excused = excused || c.has_value();
  for (const Slot& s : slots_) excused = excused || s.restart_at.has_value();
  if (tick != progress_tick_ || excused) {
    progress_tick_ = tick;
    progress_at_ = now;
    return;
  }
  if (now - progress_at_ >= o_.stall_limit) {
    std::ostringstream why;
    why << "the match made no progress for " << std::chrono::duration<double>(o_.stall_limit).count()
        << " s (newest tick seen " << tick << ")";
    abort(why.str(), "");
    monitor_.note("match: " + aborted_reason_ + ": the match is aborted");
  }
}

bool Supervisor::finish(std::chrono::milliseconds timeout) {
  continue_frozen(Clock::now(), true);
  for (Slot& s : slots_) s.restart_at.reset();
  return procs_.wait_all(timeout);
}

std::vector<ProcessRecord> Supervisor::processes() const {
  std::vector<ProcessRecord> out;
  for (const Slot& s : slots_) {
    ProcessRecord p;
    p.name = s.spec.label;
    p.restarts = s.restarts;
    for (const ChildProcess& c : procs_.children()) {
      if (c.name != s.spec.label) continue;
      p.pid = c.pid;
      p.exit_code = c.running ? -1 : c.exit_code;
      p.term_signal = c.running ? 0 : c.term_signal;
    }
    out.push_back(p);
  }
  return out;
}

bool Supervisor::all_ended_cleanly() const {
  for (const Slot& s : slots_) {
    if (s.lost_at_end) continue;
    for (auto it = procs_.children().rbegin(); it != procs_.children().rend(); ++it) {
      if (it->name != s.spec.label) continue;
      if (it->running || it->exit_code != 0) return false;
      break;
    }
  }
  return true;
}

}  // namespace legged::launch
