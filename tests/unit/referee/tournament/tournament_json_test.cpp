#include "referee/tournament/tournament_json.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace legged::referee::tournament {
namespace {

using nlohmann::json;

// Plays the first `n` matches of the seeded random script.
Tournament after(int n, uint64_t seed = 11) {
  auto t = Tournament::create(testing::shipped_def());
  EXPECT_TRUE(t.ok());
  auto results = testing::random_results(seed);
  for (int played = 0; played < n;) {
    const auto next = t->next_matches();
    if (next.empty()) break;
    EXPECT_TRUE(t->record(next[0].id, results(next[0])).ok());
    ++played;
  }
  return *t;
}

std::vector<std::string> ids(const std::vector<Fixture>& fixtures) {
  std::vector<std::string> out;
  for (const auto& f : fixtures) out.push_back(f.id + ":" + f.home + "-" + f.away);
  return out;
}

TEST(TournamentJson, RoundTripResumesToTheIdenticalStateAtEveryStage) {
  for (int n : {0, 5, 11, 14, 16, 18, 19}) {
    const Tournament t = after(n);
    const json j = to_json(t);
    auto back = tournament_from_json(json::parse(j.dump()));  // through text, as --resume does
    ASSERT_TRUE(back.ok()) << back.status().message();
    EXPECT_EQ(to_json(*back), j) << "after " << n;
    EXPECT_EQ(ids(back->next_matches()), ids(t.next_matches()));
    EXPECT_EQ(ids(back->fixtures()), ids(t.fixtures()));
    for (int p = 0; p < kPoolCount; ++p) {
      const auto a = t.standings(p);
      const auto b = back->standings(p);
      ASSERT_EQ(a.size(), b.size());
      for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].team, b[i].team);
        EXPECT_EQ(a[i].points, b[i].points);
      }
    }
    EXPECT_EQ(back->finished(), t.finished());
  }
}

TEST(TournamentJson, ResumedTournamentFinishesLikeAnUninterruptedOne) {
  Tournament whole = after(100, 5);
  ASSERT_TRUE(whole.finished());
  auto resumed = tournament_from_json(to_json(after(13, 5)));
  ASSERT_TRUE(resumed.ok());
  testing::play_all(&*resumed, testing::random_results(5));
  EXPECT_EQ(to_json(*resumed), to_json(whole));
  EXPECT_EQ(resumed->placings()->champion, whole.placings()->champion);
}

TEST(TournamentJson, TamperedStateIsRefused) {
  const json good = to_json(after(16));
  json wrong_format = good;
  wrong_format["format"] = "something-else";
  auto r = tournament_from_json(wrong_format);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("resume: not a tournament state"), std::string::npos);

  json swapped = good;
  std::swap(swapped["pools"][0]["teams"][0], swapped["pools"][1]["teams"][0]);
  r = tournament_from_json(swapped);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(), "resume: the stored pools are not the draw of seed 2258");

  json ko_draw = good;
  for (auto& res : ko_draw["results"]) {
    if (res["id"] == "qf-1") {
      res["home_goals"] = 1;
      res["away_goals"] = 1;
      res.erase("shootout");
    }
  }
  r = tournament_from_json(ko_draw);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("resume: record: qf-1"), std::string::npos) << r.status().message();

  json unknown = good;
  unknown["results"].push_back({{"id", "qf-9"}, {"home", "a"}, {"away", "b"}, {"home_goals", 1}, {"away_goals", 0}});
  r = tournament_from_json(unknown);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(), "resume: unknown match 'qf-9'");

  json no_forfeit = good;
  auto& results = no_forfeit["results"];
  for (size_t i = 0; i < results.size(); ++i) {
    if (results[i].contains("forfeit")) results.erase(i);
  }
  r = tournament_from_json(no_forfeit);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("the def's forfeit is missing"), std::string::npos) << r.status().message();

  json bad_type = good;
  bad_type["def"]["seed"] = "many";
  r = tournament_from_json(bad_type);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message().rfind("resume: def: ", 0), 0u) << r.status().message();
}

}  // namespace
}  // namespace legged::referee::tournament
