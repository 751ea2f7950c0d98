#include "referee/app/tournament/fixture_referee.h"

#include <utility>

namespace legged::referee {

namespace tour = tournament;

FixtureReferee::FixtureReferee(RefereeNodeOptions match, tour::Fixture fixture, FixtureResultSetup result_setup,
                               TournamentFiles files, int attempt)
    : match_(std::move(match)), fixture_(std::move(fixture)), result_setup_(std::move(result_setup)),
      files_(std::move(files)), attempt_(attempt) {
  live_.status = MatchStatus::kScheduled;
  live_.domain = match_.domain_id;
  live_.attempt = attempt_;
  live_.log_path = match_.log_path;
  match_.on_decided = [this](int64_t tick, const GameState& g) {
    std::lock_guard<std::mutex> lock(mu_);
    live_.status = MatchStatus::kPlaying;
    live_.tick = tick;
    live_.home_goals = g.teams[0].score;  // the home team plays red
    live_.away_goals = g.teams[1].score;
    live_.half = g.half;
    live_.half_remaining_s = g.half_remaining_s;
  };
}

FixtureReferee::~FixtureReferee() { join(); }

void FixtureReferee::start() { thread_ = std::thread([this] { run(); }); }

void FixtureReferee::join() {
  if (thread_.joinable()) thread_.join();
}

MatchLive FixtureReferee::live() const {
  std::lock_guard<std::mutex> lock(mu_);
  return live_;
}

Expected<tour::MatchResult> FixtureReferee::outcome() const {
  std::lock_guard<std::mutex> lock(mu_);
  if (!outcome_) return Status::Error(fixture_.id + ": still playing");
  return *outcome_;
}

void FixtureReferee::run() {
  const int code = run_referee_node(match_);
  Expected<tour::MatchResult> out = Status::Error(fixture_.id + ": its referee exited with code " +
                                                  std::to_string(code));
  if (code == 0) out = finish_fixture(files_, fixture_, result_setup_, attempt_, match_.domain_id);
  {
    std::lock_guard<std::mutex> lock(mu_);
    outcome_ = std::move(out);
  }
  done_.store(true);
}

}  // namespace legged::referee
