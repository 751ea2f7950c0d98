#include "launch/match_result.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace legged::launch {

using nlohmann::json;

namespace {

bool usable_referee_result(const json& r) { return r.is_object() && r.contains("score") && r["score"].is_array(); }

// The referee's result fields, rebuilt from what the monitor saw.
json from_monitor(const MatchFacts& f) {
  json events = json::array();
  json commands = json::array();
  for (const SeenEvent& e : f.events) {
    if (e.command_id.empty()) {
      events.push_back({{"tick", e.tick}, {"type", referee_event_type_name(e.type)}, {"detail", e.detail}, {"robots", e.robots}});
    } else {
      commands.push_back({{"tick", e.tick},
                          {"command_id", e.command_id},
                          {"type", referee_event_type_name(answer_event_type(e.accepted))},
                          {"detail", e.detail},
                          {"robots", e.robots}});
    }
  }
  json score = json::array({0, 0});
  int64_t ticks = 0;
  if (f.latest_game) {
    score = json::array({f.latest_game->teams[0].score, f.latest_game->teams[1].score});
    ticks = f.latest_game->tick + 1;
  }
  json r{{"home", f.home},       {"away", f.away},           {"score", score},   {"seed", f.seed},
         {"half_s", f.half_s},   {"camera", f.camera},       {"ticks", ticks},   {"sim_s", ticks * 0.04},
         {"events", events},     {"commands", commands},     {"truth_hash", nullptr}};
  if (f.latest_game) {
    r["last_game_state"] = {{"tick", f.latest_game->tick},
                            {"revision", f.latest_game->revision},
                            {"state", play_state_name(f.latest_game->state)},
                            {"half", f.latest_game->half},
                            {"half_remaining_s", f.latest_game->half_remaining_s}};
  }
  return r;
}

}  // namespace

json restart_json(const RestartRecord& r) {
  json j{{"process", r.process}, {"tick", r.tick}};
  if (r.term_signal != 0) {
    j["signal"] = r.term_signal;
  } else {
    j["exit_code"] = r.exit_code;
  }
  j["how"] = describe_exit(r.exit_code, r.term_signal);
  j["wall_s"] = r.wall_s;
  j["restarted"] = r.restarted;
  if (r.restarted) {
    j["incarnation"] = r.incarnation;
    j["backoff_ms"] = r.backoff_ms;
    j["restarted_wall_s"] = r.restarted_wall_s ? json(*r.restarted_wall_s) : json(nullptr);
  } else {
    j["why_not"] = r.why_not;
  }
  if (!r.lost_command_id.empty()) {
    j["lost_command_id"] = r.lost_command_id;
    j["lost_answered"] = r.lost_answered;
    j["returned_tick"] = r.returned_tick ? json(*r.returned_tick) : json(nullptr);
    j["returned_wall_s"] = r.returned_wall_s ? json(*r.returned_wall_s) : json(nullptr);
    j["answered_after_s"] = r.answered_after_s ? json(*r.answered_after_s) : json(nullptr);
  }
  return j;
}

json fault_json(const FaultRecord& f) {
  json j{{"kind", fault_kind_name(f.fault.kind)},
         {"process", f.fault.process},
         {"tick", f.fault.tick},
         {"origin", f.fault.origin},
         {"at_tick_seen", f.at_tick_seen ? json(*f.at_tick_seen) : json(nullptr)},
         {"wall_s", f.wall_s ? json(*f.wall_s) : json(nullptr)}};
  if (f.fault.kind == FaultKind::kFreeze) {
    j["freeze_ms"] = f.fault.freeze_ms;
    j["continued_wall_s"] = f.continued_wall_s ? json(*f.continued_wall_s) : json(nullptr);
  }
  return j;
}

json assemble_result(const json& referee_result, const MatchFacts& f) {
  const bool from_referee = usable_referee_result(referee_result);
  json r = from_referee ? referee_result : from_monitor(f);
  r["result_source"] = from_referee ? "referee" : "monitor";
  if (f.finished) {
    r["status"] = "finished";
  } else {
    if (r.contains("status")) r["referee_status"] = r["status"];
    r["status"] = "aborted";
    r["aborted_reason"] = f.aborted_reason;
    r["failed_process"] = f.failed_process.empty() ? json(nullptr) : json(f.failed_process);
  }
  json processes = json::array();
  for (const ProcessRecord& p : f.processes) {
    json j{{"name", p.name}, {"pid", p.pid}, {"exit_code", p.exit_code}, {"restarts", p.restarts}};
    if (p.term_signal != 0) j["signal"] = p.term_signal;
    processes.push_back(j);
  }
  r["processes"] = processes;
  json restarts = json::array();
  for (const RestartRecord& x : f.restarts) restarts.push_back(restart_json(x));
  r["restarts"] = restarts;
  json faults = json::array();
  for (const FaultRecord& x : f.faults) faults.push_back(fault_json(x));
  r["faults"] = faults;
  if (!f.fresh_starts.empty()) {
    json fresh = json::array();
    for (const FreshStartRecord& x : f.fresh_starts) fresh.push_back({{"process", x.process}, {"how", x.how}, {"wall_s", x.wall_s}});
    r["fresh_starts"] = fresh;
  }
  r["supervisor"] = {{"restart", restart_mode_name(f.policy.mode)},
                     {"max_restarts", f.policy.max_restarts},
                     {"restart_backoff_ms", f.policy.backoff_ms}};
  r["timing"] = f.timing;
  r["wall_s"] = f.wall_s;
  r["domain"] = f.domain;
  r["secure"] = f.secure;
  return r;
}

Status write_file_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (!target.parent_path().empty()) fs::create_directories(target.parent_path(), ec);
  const std::string tmp =
      (target.parent_path() / ("." + target.filename().string() + ".tmp." + std::to_string(getpid()))).string();
  const int fd = open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Status::Error("--result: cannot write " + tmp + ": " + std::strerror(errno));
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      close(fd);
      unlink(tmp.c_str());
      return Status::Error("--result: cannot write " + tmp + ": " + why);
    }
    done += static_cast<size_t>(n);
  }
  const bool synced = fsync(fd) == 0;
  const int sync_errno = errno;
  const bool closed = close(fd) == 0;
  if (!synced || !closed) {
    const std::string why = std::strerror(synced ? errno : sync_errno);
    unlink(tmp.c_str());
    return Status::Error("--result: cannot write " + tmp + ": " + why);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    unlink(tmp.c_str());
    return Status::Error("--result: cannot rename " + tmp + " to " + path + ": " + why);
  }
  return Status::Ok();
}

}  // namespace legged::launch
