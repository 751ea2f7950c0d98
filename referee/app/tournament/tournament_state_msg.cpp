#include "referee/app/tournament/tournament_state_msg.h"

#include <algorithm>

namespace legged::referee {

namespace tour = tournament;

namespace {

// `s` cut to a wire string<N>'s bound.
std::string bounded(const std::string& s, size_t n) { return s.size() <= n ? s : s.substr(0, n); }

uint16_t u16(int v) { return static_cast<uint16_t>(std::clamp(v, 0, 65535)); }

}  // namespace

msg::TournamentMatchStatus to_wire(MatchStatus s) {
  switch (s) {
    case MatchStatus::kWaiting:
      return msg::MATCH_STATUS_WAITING;
    case MatchStatus::kScheduled:
      return msg::MATCH_STATUS_SCHEDULED;
    case MatchStatus::kPlaying:
      return msg::MATCH_STATUS_PLAYING;
    case MatchStatus::kFinished:
      return msg::MATCH_STATUS_FINISHED;
    case MatchStatus::kForfeit:
      return msg::MATCH_STATUS_FORFEIT;
  }
  return msg::MATCH_STATUS_WAITING;
}

const char* match_status_name(MatchStatus s) {
  switch (s) {
    case MatchStatus::kWaiting:
      return "waiting";
    case MatchStatus::kScheduled:
      return "scheduled";
    case MatchStatus::kPlaying:
      return "playing";
    case MatchStatus::kFinished:
      return "finished";
    case MatchStatus::kForfeit:
      return "forfeit";
  }
  return "waiting";
}

msg::TournamentState to_state_msg(const tour::Tournament& t, const std::map<std::string, MatchLive>& live,
                                  const TournamentStateInfo& info,
                                  const std::map<std::string, std::string>& result_paths) {
  msg::TournamentState m;
  const tour::TournamentDef& def = t.def();
  m.name(bounded(def.name, 64));
  m.display_name(bounded(def.display_name, 128));
  m.seed(def.seed);
  m.half_s(def.half_s);
  m.jobs(u16(info.jobs));
  m.out_dir(bounded(info.out_dir, 256));
  m.failed(info.failed);
  m.failure(bounded(info.failure, 256));
  m.finished(t.finished());

  for (size_t p = 0; p < t.pools().size() && p < m.pools().size(); ++p) {
    msg::TournamentPoolTable& table = m.pools()[p];
    table.name(std::string(1, t.pools()[p].letter));
    table.complete(t.pool_complete(static_cast<int>(p)));
    const std::vector<tour::StandingRow> rows = t.standings(static_cast<int>(p));
    for (size_t r = 0; r < rows.size() && r < table.rows().size(); ++r) {
      msg::TournamentTableRow& w = table.rows()[r];
      w.team(bounded(rows[r].team, 32));
      w.played(u16(rows[r].played));
      w.won(u16(rows[r].won));
      w.drawn(u16(rows[r].drawn));
      w.lost(u16(rows[r].lost));
      w.goals_for(u16(rows[r].goals_for));
      w.goals_against(u16(rows[r].goals_against));
      w.points(u16(rows[r].points));
    }
  }

  const std::vector<tour::Fixture> fixtures = t.fixtures();
  for (size_t i = 0; i < fixtures.size() && i < m.matches().size(); ++i) {
    const tour::Fixture& f = fixtures[i];
    msg::TournamentMatch& w = m.matches()[i];
    w.id(bounded(f.id, 16));
    w.stage(bounded(tour::stage_name(f.stage), 24));
    w.home_team(bounded(f.home, 32));
    w.away_team(bounded(f.away, 32));
    w.seed(f.match_seed);
    w.domain(-1);
    w.tick(-1);
    MatchStatus status = MatchStatus::kWaiting;
    if (auto it = live.find(f.id); it != live.end()) {
      const MatchLive& l = it->second;
      status = l.status;
      w.domain(l.domain);
      w.attempt(u16(l.attempt));
      w.home_goals(u16(l.home_goals));
      w.away_goals(u16(l.away_goals));
      w.half(static_cast<uint8_t>(std::clamp(l.half, 0, 255)));
      w.half_remaining_s(l.half_remaining_s);
      w.tick(static_cast<int32_t>(l.tick));
      w.log_path(bounded(l.log_path, 256));
    }
    if (const tour::MatchResult* r = t.result(f.id)) {
      status = r->forfeit != tour::ForfeitBy::kNone ? MatchStatus::kForfeit : MatchStatus::kFinished;
      w.home_goals(u16(r->home_goals));
      w.away_goals(u16(r->away_goals));
      if (r->shootout) {
        w.has_shootout(true);
        w.shootout_home(u16(r->shootout->home_goals()));
        w.shootout_away(u16(r->shootout->away_goals()));
      }
      if (f.knockout()) {
        if (auto winner = t.winner(f.id)) w.winner(bounded(*winner, 32));
      }
      if (auto p = result_paths.find(f.id); p != result_paths.end()) w.result_path(bounded(p->second, 256));
    }
    w.status(to_wire(status));
  }

  if (auto p = t.placings()) {
    m.champion(bounded(p->champion, 32));
    m.runner_up(bounded(p->runner_up, 32));
    m.third(bounded(p->third, 32));
    m.fourth(bounded(p->fourth, 32));
  }
  return m;
}

}  // namespace legged::referee
