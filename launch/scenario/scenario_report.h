// Reports of a scenario run: JUnit XML (one testsuite, one testcase per
// scenario, a <failure> with the file, line, tick and assertion; the
// format GitLab, Jenkins and GitHub render) and one JSON object per
// scenario.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/status.h"
#include "launch/scenario/scenario_timeline.h"

namespace legged::launch::scenario {

struct ScenarioOutcome {
  std::string file;
  std::string name;
  bool passed = false;
  std::optional<Failure> failure;  // set when !passed
  double wall_s = 0.0;
  int64_t ticks = 0;               // the last tick the scenario saw decided
  size_t steps_done = 0, steps = 0;
  int match_exit_code = 0;
  std::string result_path;         // kept for a failed scenario (or with --keep)
  std::string log_path;
};

// "FILE:LINE: tick T: step S: message".
std::string failure_text(const ScenarioOutcome& o);
nlohmann::json outcome_json(const ScenarioOutcome& o);
// The whole suite as JUnit XML; `suite` names the testsuite.
std::string junit_xml(const std::string& suite, const std::vector<ScenarioOutcome>& outcomes);

}  // namespace legged::launch::scenario
