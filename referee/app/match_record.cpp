#include "referee/app/match_record.h"

#include <cstdio>
#include <filesystem>
#include <utility>

#include <nlohmann/json.hpp>

namespace legged::referee {

using nlohmann::json;

namespace {

std::string hex64(uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

json game_json(const GameState& g) {
  json teams = json::array();
  for (const auto& t : g.teams) {
    teams.push_back({{"name", t.name}, {"score", t.score}, {"attacks_yellow", t.attacks_yellow},
                     {"penalized", t.penalized}, {"active", t.active}});
  }
  return {{"tick", g.tick}, {"revision", g.revision}, {"state", play_state_name(g.state)}, {"half", g.half},
          {"half_remaining_s", g.half_remaining_s}, {"kickoff_team", team_colour_name(g.kickoff_team)},
          {"paused", g.paused}, {"teams", teams}};
}

}  // namespace

MatchRecord::MatchRecord(MatchRecordDef def, const RulesDef& rules) : o_(std::move(def)), rules_(rules) {}

Status MatchRecord::open_log() {
  if (o_.log_path.empty()) return Status::Ok();
  const auto dir = std::filesystem::path(o_.log_path).parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  log_.open(o_.log_path);
  if (!log_) return Status::Error("--log: cannot write " + o_.log_path);
  return Status::Ok();
}

void MatchRecord::on_tick(const legged::msg::WorldTruth& t, const RefereeStep& step) {
  hash_.add(t.state_hash());
  ticks_ = t.tick() + 1;
  for (const auto& r : t.robots()) {
    if (r.robot_id() < kMaxRobots && !r.answered()) ++missed_answers_[r.robot_id()];
  }
  if (!log_.is_open()) return;
  json robots = json::array();
  for (const auto& r : t.robots()) {
    robots.push_back({{"id", r.robot_id()}, {"x_m", r.pose().x_m()}, {"y_m", r.pose().y_m()},
                      {"heading_rad", r.pose().heading_rad()}, {"active", r.active()}, {"answered", r.answered()}});
  }
  log_ << json{{"kind", "truth"}, {"tick", t.tick()}, {"sim_time_s", t.sim_time_s()},
               {"ball", {t.ball_x_m(), t.ball_y_m()}}, {"ball_velocity", {t.ball_vx_mps(), t.ball_vy_mps()}},
               {"robots", robots}, {"paused", t.paused()}, {"state_hash", hex64(t.state_hash())}}
              .dump()
       << '\n';
  // GameState changes, ignoring the clock counting down while playing.
  const json game = game_json(step.state);
  json signature = game;
  signature.erase("tick");
  signature.erase("revision");
  signature.erase("half_remaining_s");
  if (signature != last_logged_game_) {
    log_ << json{{"kind", "game_state"}, {"game", game}}.dump() << '\n';
    last_logged_game_ = std::move(signature);
  }
  for (const auto& e : step.events) {
    log_ << json{{"kind", "event"}, {"tick", e.tick}, {"type", e.type}, {"detail", e.detail}, {"robots", e.robots}}
                .dump()
         << '\n';
  }
}

Status MatchRecord::write_result(const RefereeCore& core, bool finished) const {
  if (o_.result_path.empty()) return Status::Ok();
  const GameState& g = core.state();
  json events = json::array();
  for (const auto& e : core.events()) {
    json je{{"tick", e.tick}, {"type", e.type}, {"detail", e.detail}, {"robots", e.robots}};
    if (e.team) je["team"] = team_colour_name(*e.team);
    events.push_back(je);
  }
  json commands = json::array();
  for (const auto& a : core.answers()) {
    commands.push_back({{"tick", a.tick}, {"command_id", a.command_id}, {"verb", a.verb},
                        {"type", a.applied ? "applied" : "rejected"}, {"detail", a.detail}, {"robots", a.robots}});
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
