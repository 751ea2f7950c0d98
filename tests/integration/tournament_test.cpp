// `legged tournament` end to end over DDS: a whole RoboCup 2000 tournament
// with 2 s halves, two matches at once, finishes with a champion, writes
// every file, and --resume on the finished output replays nothing. Also its
// bad input. Wall time about a minute on two cores.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/integration/process_runner.h"

namespace legged::itest {
namespace {

using std::chrono::seconds;

TEST(Tournament, ShortTournamentFinishesWritesItsFilesAndResumesWithoutReplaying) {
  const std::string out = fresh_dir("tournament") + "/out";
  const std::vector<std::string> argv = {"legged",        "tournament",
                                         "--half",        "2",
                                         "--jobs",        "2",
                                         "--out",         out,
                                         "--domain-base", std::to_string(test_domain(0))};
  const RunResult r = run_binary(argv, seconds(300));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("champion: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("final: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("third place: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("### Pool A"), std::string::npos) << r.out;
  // Not a terminal: one plain line per played match (19: Essex v UNSW is a forfeit).
  size_t lines = 0;
  for (size_t at = r.err.find("tournament: ["); at != std::string::npos; at = r.err.find("tournament: [", at + 1)) {
    ++lines;
  }
  EXPECT_EQ(lines, 19u) << r.err;

  for (const char* f : {"state.json", "pools.md", "pools.json", "bracket.md", "bracket.json", "report.md"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  }
  const nlohmann::json state = read_json(out + "/state.json");
  ASSERT_FALSE(state.is_discarded());
  EXPECT_EQ(state["results"].size(), 20u);
  const nlohmann::json bracket = read_json(out + "/bracket.json");
  ASSERT_FALSE(bracket.is_discarded());
  ASSERT_TRUE(bracket.contains("placings")) << bracket.dump();
  const nlohmann::json forfeit = read_json(out + "/matches/pool-C-1.json");
  EXPECT_EQ(forfeit.value("status", ""), "forfeit") << forfeit.dump();
  const nlohmann::json final_match = read_json(out + "/matches/final.json");
  ASSERT_FALSE(final_match.is_discarded());
  EXPECT_EQ(final_match.value("status", ""), "finished");
  EXPECT_EQ(final_match.value("match_id", ""), "final");
  if (final_match["score"][0] == final_match["score"][1]) {
    EXPECT_TRUE(final_match.contains("shootout")) << final_match.dump();
  }

  const auto final_written = std::filesystem::last_write_time(out + "/matches/final.json");
  const RunResult again = run_binary({"legged", "tournament", "--half", "2", "--jobs", "2", "--out", out, "--resume",
                                      "--domain-base", std::to_string(test_domain(0))},
                                     seconds(60));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("19/19 matches already played"), std::string::npos) << again.err;
  EXPECT_EQ(again.err.find("tournament: ["), std::string::npos) << "a match was replayed: " << again.err;
  EXPECT_EQ(std::filesystem::last_write_time(out + "/matches/final.json"), final_written);
  const size_t champion_at = r.out.find("champion: ");
  EXPECT_EQ(again.out.substr(again.out.find("champion: "), 40), r.out.substr(champion_at, 40));
}

TEST(Tournament, BadInputIsRefusedBeforeAnythingIsPlayed) {
  expect_bad_input(run_binary({"legged", "tournament", "no/such/tournament.yaml"}, seconds(30)),
                   "error: tournament: no/such/tournament.yaml: no such file");
  expect_bad_input(run_binary({"legged", "tournament", "--jobs", "0"}, seconds(30)), "error: --jobs: ");
  expect_bad_input(run_binary({"legged", "tournament", "--half", "0"}, seconds(30)), "error: --half: ");
  expect_bad_input(run_binary({"legged", "tournament", "--half", "-1"}, seconds(30)), "error: --half: ");
}

}  // namespace
}  // namespace legged::itest
