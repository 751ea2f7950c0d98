// Bad input gets "error: <where>: <what>" and exit code 2, never a crash or
// a hang: unknown team, misspelt YAML key, half <= 0, domain out of range.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/integration/process_runner.h"

namespace legged::itest {
namespace {

using std::chrono::seconds;

TEST(BadInput, UnknownTeamIsRefusedAndTheKnownOnesListed) {
  const RunResult r = run_binary({"legged", "match", "--home", "nosuchteam", "--quiet"}, seconds(30));
  expect_bad_input(r, "error: match: --home: team 'nosuchteam': unknown team (known: ");
  EXPECT_NE(r.err.find("unsw"), std::string::npos);
}

TEST(BadInput, HalfMustBePositive) {
  expect_bad_input(run_binary({"legged", "match", "--half", "0"}, seconds(30)), "error: --half: ");
  expect_bad_input(run_binary({"legged", "match", "--half", "-5"}, seconds(30)), "error: --half: ");
  expect_bad_input(run_binary({"legged", "match", "--half", "ten"}, seconds(30)), "error: legged: ");
}

TEST(BadInput, DomainOutOfRange) {
  expect_bad_input(run_binary({"legged", "match", "--domain", "233"}, seconds(30)),
                   "error: --domain: 233 is out of range 0..232");
  expect_bad_input(run_binary({"worldsim", "--domain", "-1"}, seconds(30)), "error: --domain: -1 is out of range");
  expect_bad_input(run_binary({"robot", "--team", "red", "--player", "1", "--domain", "999"}, seconds(30)),
                   "error: --domain: 999 is out of range");
}

TEST(BadInput, RobotArgumentsAreChecked) {
  expect_bad_input(run_binary({"robot", "--team", "green", "--player", "1"}, seconds(30)), "error: robot: ");
  expect_bad_input(run_binary({"robot", "--team", "red", "--player", "4"}, seconds(30)), "error: robot: ");
  expect_bad_input(run_binary({"robot", "--team", "red", "--player", "1", "--team-config", "nosuch"}, seconds(30)),
                   "error: --team-config: team 'nosuch': unknown team");
}

TEST(BadInput, MisspeltYamlKeyNamesFileLineAndKey) {
  const std::string dir = fresh_dir("bad_config");
  std::filesystem::copy(std::string(LEGGED_SOURCE_DIR) + "/configs", dir + "/configs",
                        std::filesystem::copy_options::recursive);
  {
    std::ofstream f(dir + "/configs/field.yaml");
    f << "length_m: 3.0\nwidht_m: 2.0\n";
  }
  const RunResult r = run_binary({"legged", "match", "--config-dir", dir + "/configs", "--half", "1"}, seconds(60));
  expect_bad_input(r, "configs/field.yaml:2: widht_m: unknown key (did you mean 'width_m'?)");
}

TEST(BadInput, MalformedTeamConfigIsRefused) {
  const std::string dir = fresh_dir("bad_team");
  std::filesystem::copy(std::string(LEGGED_SOURCE_DIR) + "/configs", dir + "/configs",
                        std::filesystem::copy_options::recursive);
  {
    std::ofstream f(dir + "/configs/teams/broken.yaml");
    f << "display_name: Broken\nwalk:\n  pg: [1, 2\n";
  }
  const RunResult r =
      run_binary({"legged", "match", "--config-dir", dir + "/configs", "--home", "broken"}, seconds(30));
  expect_bad_input(r, "broken.yaml:");
  EXPECT_NE(r.err.find("YAML syntax error"), std::string::npos) << r.err;
}

TEST(BadInput, HelpExplainsAndExitsZero) {
  const RunResult r = run_binary({"legged", "match", "--help"}, seconds(30));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--home"), std::string::npos);
  EXPECT_NE(r.out.find("--realtime"), std::string::npos);
}

}  // namespace
}  // namespace legged::itest
