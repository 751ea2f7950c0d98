// Reads a scenario file (format: docs/scenarios.md). Strict: an unknown
// key, a missing one, a wrong type or value is an error whose message is
// "FILE:LINE: what" (the caller prints "error: " before it, exit 2).
#pragma once

#include <string>

#include "common/core/status.h"
#include "launch/scenario/scenario_def.h"

namespace legged::launch::scenario {

Expected<Scenario> load_scenario(const std::string& path);
// The same from text; `name` stands in for the file name in errors.
Expected<Scenario> parse_scenario(const std::string& text, const std::string& name);

}  // namespace legged::launch::scenario
