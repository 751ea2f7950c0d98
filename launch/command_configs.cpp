#include "launch/command_configs.h"

#include <CLI/CLI.hpp>

#include "common/config/config_paths.h"
#include "robot/perception/robots/robot_distance_file.h"

namespace legged::launch {

void add_config_dir_option(CLI::App& sub, std::string* config_dir) {
  sub.add_option("--config-dir", *config_dir,
                 "configs/ directory (default: $LEGGED_CONFIG_DIR, else the source tree's)");
}

Expected<CommandConfigs> load_command_configs(const std::string& command, const std::string& config_dir_option,
                                              const std::vector<TeamRequest>& teams) {
  CommandConfigs c;
  c.dir = config_dir(config_dir_option);
  auto field = FieldModel::load(c.dir + "/field.yaml");
  if (!field) return field.status();
  c.field = *field;
  auto robot = RobotModel::load(c.dir + "/robot.yaml");
  if (!robot) return robot.status();
  c.robot = *robot;
  auto robot_distance = robot::load_robot_distance(robot::robot_distance_path(c.dir));
  if (!robot_distance) return robot_distance.status();
  c.robot_distance = *robot_distance;
  auto rules = referee::RulesDef::load(c.dir + "/rules/robocup2000.yaml");
  if (!rules) return rules.status();
  c.rules = *rules;
  for (const TeamRequest& request : teams) {
    auto path = team_config_path(c.dir, request.name);
    if (!path) return Status::Error(command + ": " + request.option + ": " + path.status().message());
    auto team = TeamConfig::load(*path);
    if (!team) return team.status();
    c.teams.push_back(*team);
  }
  return c;
}

}  // namespace legged::launch
