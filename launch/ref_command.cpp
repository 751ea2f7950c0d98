#include "launch/ref_command.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/dds/dds_context.h"
#include "common/dds/game_msg.h"
#include "common/dds/topics.h"
#include "gamePubSubTypes.h"
#include "launch/command_configs.h"
#include "refereePubSubTypes.h"

namespace legged::launch {

namespace msg = legged::msg;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

void add_ref_options(CLI::App& sub, RefOptions& o) {
  sub.description(
      "inject a referee command into a running match and print the referee's answer\n"
      "  commands: pause | resume | status | dropball | goal <team> | kickoff <team> |\n"
      "            penalize <team> <player> [--reason R] | unpenalize <team> <player> |\n"
      "            state initial|ready|set|playing|finished\n"
      "            place ball X_M Y_M | place <team> <player> X_M Y_M HEADING_RAD\n"
      "  <team>: red, blue or a team config name; <player>: 1..3\n"
      "  exit: 0 applied, 1 rejected or no answer, 2 bad arguments");
  sub.add_option("--domain", o.domain_id, "DDS domain id of the match (0..232)")->capture_default_str();
  sub.add_option("--timeout-s", o.timeout_s, "longest wait for the referee's answer")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub.add_flag("--json", o.json, "print the answer as one JSON object on the last line");
  sub.add_option("--id", o.command_id, "command id (default: a fresh unique one; an id is applied once)");
  sub.add_option("--reason", o.reason, "why (penalize)");
  add_config_dir_option(sub, &o.config_dir);
  sub.add_option("--dds-profile", o.dds_profile, "DDS XML profile (default: configs/dds/loopback.xml)");
  dds::add_secure_options(sub, o.security);
  sub.add_option("--identity", o.identity, "with --secure: the identity whose keys send the command")
      ->capture_default_str();
  sub.add_option("command", o.verb, "the command (see below)")->required();
  sub.add_option("args", o.args, "its arguments");
}

std::string check_ref_arguments(const RefOptions& o) {
  const std::string& v = o.verb;
  const size_t n = o.args.size();
  auto count = [&](size_t want, const char* usage) -> std::string {
    if (n == want) return "";
    return v + " takes " + usage + " (got " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") + ")";
  };
  if (v == "pause" || v == "resume" || v == "status" || v == "dropball") return count(0, "no arguments");
  if (v == "goal" || v == "kickoff") return count(1, "<team>");
  if (v == "penalize" || v == "unpenalize") {
    if (std::string e = count(2, "<team> <player>"); !e.empty()) return e;
    if (o.args[1] != "1" && o.args[1] != "2" && o.args[1] != "3") return "<player> must be 1, 2 or 3, not " + o.args[1];
    return "";
  }
  if (v == "state") {
    if (std::string e = count(1, "initial|ready|set|playing|finished"); !e.empty()) return e;
    static const std::set<std::string> kStates{"initial", "ready", "set", "playing", "finished"};
    if (!kStates.count(o.args[0])) return "state must be initial, ready, set, playing or finished, not " + o.args[0];
    return "";
  }
  if (v == "place") {
    // The referee checks the numbers and the field; here only the shape.
    if (n >= 1 && o.args[0] == "ball") return count(3, "ball X_M Y_M");
    return count(5, "ball X_M Y_M or <team> <player> X_M Y_M HEADING_RAD");
  }
  return "unknown command " + v +
         " (pause, resume, goal, penalize, unpenalize, state, dropball, kickoff, place, status)";
}

namespace {

// Unique per process and call: the pid and the clock, which never repeat
// together on one host.
std::string fresh_command_id() {
  char host[64] = {};
  gethostname(host, sizeof host - 1);
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
  std::ostringstream id;
  id << "ref-" << host << "-" << getpid() << "-" << ns;
  return id.str().substr(0, 64);
}

std::string game_text(const GameState& g) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << "game: " << play_state_name(g.state) << (g.paused ? " (paused)" : "") << ", half " << g.half << ", "
    << g.half_remaining_s << " s left, kick-off " << team_colour_name(g.kickoff_team) << "  (tick " << g.tick
    << ", revision " << g.revision << ")\n";
  for (int t = 0; t < 2; ++t) {
    const TeamGameState& team = g.teams[t];
    const TeamColour colour = static_cast<TeamColour>(t);
    s << "  " << team_colour_name(colour) << " " << team.name << ": " << team.score << ", attacks "
      << (team.attacks_yellow ? "yellow" : "blue");
    std::string penalized, inactive;
    for (int p = 0; p < kPlayersPerTeam; ++p) {
      const std::string name = RobotId{colour, p + 1}.name();
      if (team.penalized[p]) {
        std::ostringstream one;
        one.setf(std::ios::fixed);
        one.precision(1);
        one << (penalized.empty() ? "" : ", ") << name << " (" << team.penalty_remaining_s[p] << " s left)";
        penalized += one.str();
      }
      if (!team.active[p]) inactive += (inactive.empty() ? "" : ", ") + name;
    }
    s << "; penalized: " << (penalized.empty() ? "none" : penalized) << "; inactive: "
      << (inactive.empty() ? "none" : inactive) << "\n";
  }
  return s.str();
}

nlohmann::json game_json(const GameState& g) {
  nlohmann::json teams = nlohmann::json::array();
  for (const auto& t : g.teams) {
    teams.push_back({{"name", t.name}, {"score", t.score}, {"attacks_yellow", t.attacks_yellow},
                     {"penalized", t.penalized}, {"penalty_remaining_s", t.penalty_remaining_s},
                     {"active", t.active}});
  }
  return {{"tick", g.tick}, {"revision", g.revision}, {"state", play_state_name(g.state)}, {"half", g.half},
          {"half_remaining_s", g.half_remaining_s}, {"kickoff_team", team_colour_name(g.kickoff_team)},
          {"paused", g.paused}, {"teams", teams}};
}

}  // namespace

int run_ref(RefOptions o) {
  if (std::string e = check_ref_arguments(o); !e.empty()) return cli::fail("ref: " + e);
  if (Status s = dds::check_domain_id(o.domain_id); !s.ok()) return cli::fail("ref: " + s.message());
  if (!(o.timeout_s > 0.0)) return cli::fail("ref: --timeout-s must be positive");
  o.config_dir = config_dir(o.config_dir);
  if (o.dds_profile.empty()) o.dds_profile = dds::default_profile_path(o.config_dir);
  {
    auto identity = dds::parse_identity(o.identity);
    if (!identity) return cli::fail("ref: --identity: " + identity.status().message());
    if (Status s = dds::configure_security(o.security, o.config_dir, *identity); !s.ok()) return cli::fail("ref: " + s.message());
  }
  if (o.command_id.empty()) o.command_id = fresh_command_id();
  if (o.command_id.size() > 64) return cli::fail("ref: --id: at most 64 characters");
  if (o.reason.size() > 128) return cli::fail("ref: --reason: at most 128 characters");

  auto ctx = dds::DdsContext::create(o.domain_id, o.dds_profile, "legged ref");
  if (!ctx) return cli::fail(ctx.status(), cli::kExitFailed);
  dds::TopicWriter<msg::RefereeCommand, msg::RefereeCommandPubSubType> command_writer;
  dds::TopicReader<msg::RefereeEvent, msg::RefereeEventPubSubType> event_reader;
  dds::TopicReader<msg::GameState, msg::GameStatePubSubType> game_reader;
  for (Status s : {command_writer.init(**ctx, dds::kRefereeCommand.name, dds::kRefereeCommand.writer_profile),
                   event_reader.init(**ctx, dds::kRefereeEvent.name, dds::kRefereeEvent.reader_profile),
                   game_reader.init(**ctx, dds::kGameState.name, dds::kGameState.reader_profile)}) {
    if (!s.ok()) return cli::fail(s, cli::kExitFailed);
  }

  msg::RefereeCommand command;
  command.command_id(o.command_id);
  command.verb(o.verb);
  for (const std::string& a : o.args) command.args().push_back(a.substr(0, 64));
  command.reason(o.reason);

  std::optional<GameState> game;
  auto take_games = [&] {
    game_reader.take_all([&](const msg::GameState& m) {
      GameState g;
      if (from_msg(m, &g) && (!game || g.revision >= game->revision)) game = g;
    });
  };
  std::optional<msg::RefereeEvent> answer;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.timeout_s));
  std::optional<Clock::time_point> last_sent;
  while (!answer) {
    const auto now = Clock::now();
    if (now >= deadline) {
      std::ostringstream s;
      s << "ref: no referee answered within " << o.timeout_s << " s (domain " << o.domain_id << ")";
      return cli::fail(s.str(), cli::kExitFailed);
    }
    // A command written before the referee's reader matched would be lost
    // (volatile); resends are harmless, the referee applies an id once.
    if (command_writer.matched() > 0 && (!last_sent || now - *last_sent >= std::chrono::seconds(1))) {
      if (!command_writer.write(command)) return cli::fail("ref: DDS refused the RefereeCommand", cli::kExitFailed);
      last_sent = now;
    }
    event_reader.take_all([&](const msg::RefereeEvent& e) {
      if (!answer && e.command_id() == o.command_id) answer = e;
    });
    if (!answer) event_reader.wait(milliseconds(50));
  }
  take_games();
  if (o.verb == "status") {
    // The GameState the referee published by the answer's tick, if it comes soon.
    const auto until = std::min(deadline, Clock::now() + milliseconds(500));
    while ((!game || game->tick < answer->tick()) && Clock::now() < until) {
      game_reader.wait(milliseconds(20));
      take_games();
    }
  }

  const bool applied = answer->accepted();
  std::printf("%s: %s (tick %d)\n", applied ? "applied" : "rejected", answer->detail().c_str(), answer->tick());
  if (o.verb == "status" && game) std::fputs(game_text(*game).c_str(), stdout);
  if (o.json) {
    nlohmann::json j{{"command_id", o.command_id}, {"verb", o.verb}, {"type", answer->type()}, {"applied", applied},
                     {"detail", answer->detail()}, {"tick", answer->tick()},
                     {"robots", std::vector<int>(answer->robot_ids().begin(), answer->robot_ids().end())}};
    if (o.verb == "status" && game) j["game"] = game_json(*game);
    std::printf("%s\n", j.dump().c_str());
  }
  std::fflush(stdout);
  if (!applied) {
    std::fprintf(stderr, "error: ref: %s rejected: %s\n", o.verb.c_str(), answer->detail().c_str());
    return cli::kExitFailed;
  }
  return cli::kExitOk;
}

}  // namespace legged::launch
