// The same seed and configs give the identical match (score, events, truth
// hash) over DDS with real processes; another seed gives another match.
#include <gtest/gtest.h>

#include "tests/integration/process_runner.h"

namespace legged::itest {
namespace {

nlohmann::json play(const std::string& dir, const std::string& name, int seed, int domain_slot) {
  const std::string result = dir + "/" + name + ".json";
  const RunResult r = run_binary({"legged", "match", "--half", "20", "--seed", std::to_string(seed), "--domain",
                                  std::to_string(test_domain(domain_slot)), "--result", result, "--quiet"},
                                 std::chrono::seconds(240));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  return read_json(result);
}

TEST(Determinism, SameSeedGivesTheSameMatchAndAnotherSeedDoesNot) {
  const std::string dir = fresh_dir("determinism");
  const nlohmann::json a = play(dir, "a", 23, 1);
  const nlohmann::json b = play(dir, "b", 23, 2);  // another domain: only the seed matters
  const nlohmann::json c = play(dir, "c", 24, 3);
  ASSERT_FALSE(a.is_discarded());
  ASSERT_FALSE(b.is_discarded());
  ASSERT_FALSE(c.is_discarded());
  EXPECT_EQ(a["score"], b["score"]);
  EXPECT_EQ(a["events"], b["events"]);
  EXPECT_EQ(a["ticks"], b["ticks"]);
  EXPECT_EQ(a["truth_hash"], b["truth_hash"]);
  EXPECT_NE(a["truth_hash"], c["truth_hash"]);
}

}  // namespace
}  // namespace legged::itest
