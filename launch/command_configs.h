// The configuration every `legged` subcommand reads, loaded one way: the
// configs/ directory (--config-dir, else LEGGED_CONFIG_DIR, else the source
// tree's), its field, robot, robot distance curve and rules, and the teams
// the command's options name. A command calls load_command_configs() once,
// after parsing and before running, so a bad file or an unknown team is
// refused before any work with the same message in every command.
//
// REQUIRES: `command` (e.g. "match-eval") and each team's option (e.g.
//           "--home") for the messages.
// PROVIDES: the loaded values, or the first problem as a Status:
//           "<file>:<line>: <key>: <what>" for a bad file (robot distance:
//           "<file>: <what>"), "<command>: <option>: team '<name>': unknown
//           team (known: ...)" for a name with no file. Reads files only.
#pragma once

#include <string>
#include <vector>

#include "common/config/robot_model.h"
#include "common/core/status.h"
#include "common/field/field_model.h"
#include "referee/rules/referee_core.h"
#include "robot/core/team_config.h"
#include "robot/perception/robots/robot_distance.h"

namespace CLI {
class App;
}

namespace legged::launch {

// Registers --config-dir (the configs/ directory; default: LEGGED_CONFIG_DIR,
// else the source tree's) on a subcommand.
void add_config_dir_option(CLI::App& sub, std::string* config_dir);

// A team a command's option names: {"--home", "unsw"}.
struct TeamRequest {
  std::string option;
  std::string name;
};

struct CommandConfigs {
  std::string dir;                    // the configs/ directory read
  FieldModel field;                   // field.yaml
  RobotModel robot;                   // robot.yaml
  robot::RobotDistanceFit robot_distance;  // vision/robot_distance.yaml
  referee::RulesDef rules;            // rules/robocup2000.yaml
  std::vector<TeamConfig> teams;      // teams/<name>.yaml, in the order asked
};

Expected<CommandConfigs> load_command_configs(const std::string& command, const std::string& config_dir_option,
                                              const std::vector<TeamRequest>& teams = {});

}  // namespace legged::launch
