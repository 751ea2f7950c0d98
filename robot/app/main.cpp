// robot: one legged-league robot's onboard software over DDS.
#include <CLI/CLI.hpp>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/dds/dds_context.h"
#include "robot/app/robot_node.h"

int main(int argc, char** argv) {
  legged::robot::RobotNodeOptions o;
  std::string team = "red";
  int player = 1;
  CLI::App app{
      "robot: one robot of a legged-league match, running vision -> recognition -> world model ->\n"
      "behaviour -> motion once per 40 ms camera frame. It reads only its own SensorFrame, the\n"
      "GameState and its team's messages, and answers with an ActuatorCommand each tick.\n"
      "Usually started by `legged match`; by hand: robot --team red --player 2 --domain 7",
      "robot"};
  app.add_option("--team", team, "uniform colour: red or blue")->check(CLI::IsMember({"red", "blue"}))->required();
  app.add_option("--player", player, "player number 1..3 (1 is the goalie)")->check(CLI::Range(1, 3))->required();
  app.add_option("--team-config", o.team_config, "team config name under configs/teams/")->capture_default_str();
  legged::dds::add_process_options(app, o);
  app.add_option("--timing-out", o.timing_out, "write the mean brain cycle time as JSON here at the end");
  app.add_option("--colour-table", o.colour_table,
                 "colour table (.lct) for image camera mode (default: the build's colour/default.lct, "
                 "or $LEGGED_COLOUR_TABLE)");
  app.add_option("--dump", o.dump_dir,
                 "write what the robot sees as PNGs here: camera image, classified image and recognised\n"
                 "objects side by side, <robot>-tick<NNNNNN>.png, every --dump-every frames");
  app.add_option("--dump-every", o.dump_every, "with --dump: one frame in this many (25 = one per second)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  std::string teamcomm = "on";
  app.add_option("--teamcomm", teamcomm, "team messages: on (publish and read the team's topic) or off (neither)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  app.add_option("--teamcomm-wait-ms", o.teamcomm_wait_ms,
                 "longest wait for a teammate's due report before that teammate counts as silent")
      ->check(CLI::Range(1, 60000))
      ->capture_default_str();
  if (auto code = legged::cli::parse(app, argc, argv)) return *code;
  o.teamcomm = teamcomm == "on";
  if (auto s = legged::dds::resolve_process_options(o); !s.ok()) return legged::cli::fail(s);
  o.id = legged::RobotId{*legged::parse_team_colour(team), player};
  if (auto s = legged::dds::configure_process_security(o, legged::dds::SecurityIdentity::of_robot(o.id)); !s.ok())
    return legged::cli::fail(s);
  return legged::robot::run_robot_node(o);
}
