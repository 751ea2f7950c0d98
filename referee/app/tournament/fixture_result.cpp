#include "referee/app/tournament/fixture_result.h"

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "referee/app/tournament/shootout_kick.h"

namespace legged::referee {

namespace tour = tournament;
using nlohmann::json;

Expected<tour::MatchResult> finish_fixture(const TournamentFiles& files, const tour::Fixture& f,
                                           const FixtureResultSetup& setup, int tries, int domain) {
  const std::string from = files.referee_result_path(f.id);
  std::ifstream in(from);
  json r = json::parse(in, nullptr, false);
  in.close();
  if (r.is_discarded() || !r.contains("score") || !r["score"].is_array() || r["score"].size() != 2) {
    return Status::Error(f.id + ": no readable result at " + from);
  }
  if (r.value("status", "") != "finished") return Status::Error(f.id + ": match status " + r.value("status", "?"));
  if (r.value("home", "") != f.home || r.value("away", "") != f.away) {
    return Status::Error(f.id + ": " + from + " is a match of other teams");
  }
  tour::MatchResult result;
  result.home_goals = r["score"][0].get<int>();
  result.away_goals = r["score"][1].get<int>();
  r["match_id"] = f.id;
  r["stage"] = tour::stage_name(f.stage);
  r["tries"] = tries;
  r["domain"] = domain;
  if (f.knockout() && result.home_goals == result.away_goals) {
    ShootoutSetup s{setup.field,  setup.robot,  setup.robot_distance, setup.home, setup.away, f.match_seed, setup.kick_s,
                    setup.max_sudden_death_rounds};
    const auto start = std::chrono::steady_clock::now();
    auto shootout = simulate_shootout(s);
    if (!shootout) return Status::Error(f.id + ": shoot-out: " + shootout.status().message());
    result.shootout = *shootout;
    r["shootout"] = {{"home_kicks", shootout->home_kicks},
                     {"away_kicks", shootout->away_kicks},
                     {"score", {shootout->home_goals(), shootout->away_goals()}},
                     {"kick_s", setup.kick_s},
                     {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}};
    if (shootout->by_lot) r["shootout"]["by_lot"] = *shootout->by_lot == tour::Side::kHome ? "home" : "away";
  }
  if (Status s = write_file_atomically(files.match_path(f.id, ".json"), r.dump(2) + "\n"); !s.ok()) return s;
  return result;
}

}  // namespace legged::referee
