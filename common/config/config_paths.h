// Where configuration files live. The default is the configs/ folder of the
// source tree the binaries were built from; LEGGED_CONFIG_DIR or a tool's
// --config-dir overrides it.
#pragma once

#include <string>
#include <vector>

#include "common/core/status.h"

namespace legged {

// configs/ directory to use: `override_dir` if not empty, else
// $LEGGED_CONFIG_DIR, else the source tree's configs/.
std::string config_dir(const std::string& override_dir = "");

// configs/teams/<name>.yaml, or an error listing the known team names.
Expected<std::string> team_config_path(const std::string& dir, const std::string& team_name);

// Names of the team configs present in <dir>/teams, sorted.
std::vector<std::string> known_team_names(const std::string& dir);

}  // namespace legged
