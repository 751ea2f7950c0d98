// A small match log for the matchlog tests: every record kind, several
// ticks, bodies shaped as log_record.h says (a meta record first, a truth
// per tick, robot statuses every second tick, a game state change and an
// event now and then).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/matchlog/log_record.h"

namespace legged::matchlog::test {

inline LogRecord make_record(RecordKind kind, int64_t tick, nlohmann::json body) {
  LogRecord r;
  r.kind = kind;
  r.tick = tick;
  r.body = std::move(body);
  return r;
}

inline std::vector<LogRecord> sample_log(int ticks) {
  using nlohmann::json;
  std::vector<LogRecord> out;
  out.push_back(make_record(RecordKind::kMeta, 0,
                            {{"home", "unsw"}, {"away", "cmu"}, {"seed", 7}, {"half_s", 600.0}, {"camera", "blobs"}}));
  for (int t = 0; t < ticks; ++t) {
    json robots = json::array();
    for (int id = 0; id < 6; ++id) {
      robots.push_back({{"id", id},
                        {"x_m", std::sin(0.01 * t + id)},
                        {"y_m", 0.5 * std::cos(0.02 * t - id)},
                        {"heading_rad", std::fmod(0.03 * t + id, 3.0)},
                        {"active", true},
                        {"answered", t % 97 != id}});
    }
    out.push_back(make_record(RecordKind::kTruth, t,
                              {{"tick", t},
                               {"sim_time_s", 0.04 * t},
                               {"ball", {0.001 * t, -0.002 * t}},
                               {"ball_velocity", {0.1, -0.2}},
                               {"robots", robots},
                               {"paused", false},
                               {"state_hash", "00000000000000" + std::to_string(10 + t % 90)}}));
    if (t % 50 == 0) {
      json team = {{"name", "unsw"},
                   {"score", t / 50},
                   {"attacks_yellow", true},
                   {"penalized", {false, false, false}},
                   {"active", {true, true, true}}};
      out.push_back(make_record(RecordKind::kGameState, t,
                                {{"game",
                                  {{"tick", t},
                                   {"revision", t / 50 + 1},
                                   {"state", "playing"},
                                   {"half", 1},
                                   {"half_remaining_s", 600.0 - 0.04 * t},
                                   {"kickoff_team", "red"},
                                   {"paused", false},
                                   {"teams", {team, team}}}}}));
      out.push_back(
          make_record(RecordKind::kEvent, t,
                      {{"tick", t}, {"type", "goal"}, {"detail", "goal \"quoted\" \xc3\xa9"}, {"robots", {1, 4}}}));
    }
    if (t % 2 == 0) {
      for (int id = 0; id < 6; ++id) {
        const int belief_tick = id == 5 ? t - 1 : t;  // one robot's status came a tick late
        out.push_back(make_record(
            RecordKind::kRobotStatus, t,
            {{"tick", belief_tick},
             {"id", id},
             {"belief", {{"x_m", 0.1 * id}, {"y_m", -0.1 * id}, {"heading_rad", 0.5}, {"confidence", 0.75}}},
             {"ball_known", id % 2 == 0},
             {"ball", {0.25, -0.125}},
             {"ball_confidence", 0.5},
             {"skill", "chase_ball"}}));
      }
    }
  }
  return out;
}

}  // namespace legged::matchlog::test
