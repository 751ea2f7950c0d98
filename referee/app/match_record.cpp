#include "referee/app/match_record.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/matchlog/wire_bodies.h"
#include "status.h"

namespace legged::referee {

using nlohmann::json;

namespace {

// The bodies of the log's records (common/matchlog/log_record.h gives
// their shapes).

json meta_body(const MatchRecordDef& def, const RulesDef& rules) {
  return {{"home", def.home}, {"away", def.away}, {"seed", def.seed}, {"half_s", rules.half_s},
          {"camera", def.camera_mode}};
}

json game_state_body(const GameState& g) { return {{"game", matchlog::game_object(g)}}; }

json game_state_signature(const json& body) {
  json signature = body.at("game");
  signature.erase("tick");
  signature.erase("revision");
  signature.erase("half_remaining_s");
  return signature;
}

json event_body(const GameEvent& e) {
  return {{"tick", e.tick}, {"type", referee_event_type_name(e.type)}, {"detail", e.detail}, {"robots", e.robots}};
}

}  // namespace

MatchRecord::MatchRecord(MatchRecordDef def, const RulesDef& rules) : o_(std::move(def)), rules_(rules) {}

Status MatchRecord::open_log() {
  if (o_.log_path.empty()) return Status::Ok();
  auto writer = matchlog::open_log_writer(o_.log_path);
  if (!writer) return writer.status();
  log_ = std::move(*writer);
  log_status_ = Status::Ok();
  last_logged_game_ = nullptr;
  newest_status_ = {};
  logged_status_tick_.fill(-1);
  log(matchlog::RecordKind::kMeta, 0, meta_body(o_, rules_));
  return log_status_;
}

void MatchRecord::log(matchlog::RecordKind kind, int64_t tick, nlohmann::json body) {
  if (!log_status_.ok()) return;
  matchlog::LogRecord r;
  r.kind = kind;
  r.tick = tick;
  r.body = std::move(body);
  log_status_ = log_->write(r);
}

void MatchRecord::on_tick(const legged::msg::WorldTruth& t, const RefereeStep& step) {
  hash_.add(t.state_hash());
  ticks_ = t.tick() + 1;
  for (const auto& r : t.robots()) {
    if (r.robot_id() < kMaxRobots && !r.answered()) ++missed_answers_[r.robot_id()];
  }
  if (!log_) return;
  log(matchlog::RecordKind::kTruth, t.tick(), matchlog::truth_body(t));
  // GameState changes, ignoring the clock counting down while playing.
  json game = game_state_body(step.state);
  json signature = game_state_signature(game);
  if (signature != last_logged_game_) {
    log(matchlog::RecordKind::kGameState, t.tick(), std::move(game));
    last_logged_game_ = std::move(signature);
  }
  for (const auto& e : step.events) log(matchlog::RecordKind::kEvent, t.tick(), event_body(e));
  if (t.tick() % kRobotStatusEveryTicks == 0) log_robot_statuses(t.tick());
}

void MatchRecord::on_robot_status(const legged::msg::RobotStatus& s) {
  if (!log_ || s.robot_id() >= kMaxRobots) return;
  auto& newest = newest_status_[s.robot_id()];
  if (!newest || s.tick() > newest->tick()) newest = s;
}

void MatchRecord::log_robot_statuses(int64_t tick) {
  for (int w = 0; w < kMaxRobots; ++w) {
    const auto& s = newest_status_[w];
    if (!s || s->tick() <= logged_status_tick_[w]) continue;
    logged_status_tick_[w] = s->tick();
    log(matchlog::RecordKind::kRobotStatus, tick, matchlog::robot_status_body(*s));
  }
}

Status MatchRecord::close_log() {
  if (!log_) return Status::Ok();
  const Status closed = log_->close();
  log_.reset();
  if (log_status_.ok()) log_status_ = closed;
  return log_status_;
}

MatchRecord::~MatchRecord() { close_log(); }

Status MatchRecord::write_result(const RefereeCore& core, bool finished) const {
  if (o_.result_path.empty()) return Status::Ok();
  const GameState& g = core.state();
  json events = json::array();
  for (const auto& e : core.events()) {
    json je{{"tick", e.tick}, {"type", referee_event_type_name(e.type)}, {"detail", e.detail}, {"robots", e.robots}};
    if (e.team) je["team"] = team_colour_name(*e.team);
    events.push_back(je);
  }
  json commands = json::array();
  for (const auto& a : core.answers()) {
    commands.push_back({{"tick", a.tick}, {"command_id", a.command_id}, {"verb", a.verb},
                        {"type", referee_event_type_name(answer_event_type(a.applied))}, {"detail", a.detail}, {"robots", a.robots}});
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  json result{{"home", o_.home},
              {"away", o_.away},
              {"score", {g.teams[0].score, g.teams[1].score}},
              {"status", finished ? "finished" : "stopped"},
              {"seed", o_.seed},
              {"half_s", rules_.half_s},
              {"camera", o_.camera_mode},
              {"ticks", ticks_},
              {"playing_ticks", core.playing_ticks()},
              {"missed_answers", missed_answers_},
              {"sim_s", ticks_ * 0.04},
              {"wall_s", wall_s},
              {"events", events},
              {"commands", commands},
              {"truth_hash", hex64(hash_.value())}};
  const auto dir = std::filesystem::path(o_.result_path).parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  std::ofstream out(o_.result_path);
  if (!out) return Status::Error("--result: cannot write " + o_.result_path);
  out << result.dump(2) << '\n';
  return out ? Status::Ok() : Status::Error("--result: cannot write " + o_.result_path);
}

}  // namespace legged::referee
