#include "launch/tournament/fixture_processes.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "launch/match_result.h"

namespace legged::launch {

using Clock = std::chrono::steady_clock;

FixtureProcesses::FixtureProcesses(FixtureLaunch launch) : launch_(std::move(launch)) {
  const MatchOptions& o = launch_.match;
  monitor_ = std::make_unique<MatchMonitor>(o.domain_id, o.dds_profile, launch_.home_display, launch_.away_display,
                                            2.0 * o.half_s, false);
  std::vector<SupervisedProcess> processes;
  for (SupervisedProcess& p : match_processes(o, launch_.logs_dir + "/unused-referee-result.json", launch_.logs_dir)) {
    if (p.name != "referee") processes.push_back(std::move(p));
  }
  SupervisorOptions so;
  so.policy = RestartPolicy{*parse_restart_mode(o.restart), o.max_restarts, o.restart_backoff_ms};
  so.stall_limit = std::chrono::seconds(2 * o.peer_timeout_s + 30);
  sup_ = std::make_unique<Supervisor>(procs_, *monitor_, so, std::move(processes), std::vector<Fault>{}, Clock::now());
}

FixtureProcesses::~FixtureProcesses() { procs_.stop_all(); }

Status FixtureProcesses::start() { return sup_->start_all(); }

void FixtureProcesses::step() {
  if (ended_) return;
  if (ending_) {
    procs_.poll();
    if (!procs_.any_running() || Clock::now() >= end_by_) {
      procs_.stop_all();
      ended_ = true;
      write_supervision();
      if (finished_) remove_journals();
    }
    return;
  }
  monitor_->poll();
  if (sup_->step() == Supervisor::State::kAborted) {
    procs_.stop_all();
    ended_ = true;
    write_supervision();
  }
}

void FixtureProcesses::end(std::chrono::milliseconds grace, bool finished) {
  if (ending_ || ended_) return;
  ending_ = true;
  finished_ = finished;
  end_by_ = Clock::now() + grace;
}

void FixtureProcesses::remove_journals() const {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(launch_.logs_dir, ec)) {
    if (e.path().filename().string().find(".journal") != std::string::npos) std::filesystem::remove_all(e.path(), ec);
  }
}

void FixtureProcesses::stop_now() {
  if (ended_) return;
  if (!ending_) finished_ = false;
  ending_ = true;
  end_by_ = Clock::now();
}

void FixtureProcesses::write_supervision() const {
  nlohmann::json processes = nlohmann::json::array();
  for (const ProcessRecord& p : sup_->processes()) {
    processes.push_back({{"name", p.name}, {"pid", p.pid}, {"exit_code", p.exit_code}, {"restarts", p.restarts}});
  }
  nlohmann::json restarts = nlohmann::json::array();
  for (const RestartRecord& r : sup_->restarts()) restarts.push_back(restart_json(r));
  nlohmann::json j{{"match_id", launch_.id},   {"attempt", launch_.attempt},
                   {"domain", domain()},        {"processes", processes},
                   {"restarts", restarts},      {"aborted", aborted()},
                   {"aborted_reason", sup_->aborted_reason()}};
  (void)write_file_atomically(launch_.logs_dir + "/supervision.json", j.dump(2) + "\n");
}

}  // namespace legged::launch
