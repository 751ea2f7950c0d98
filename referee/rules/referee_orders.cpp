// RefereeCore's operator orders (RefereeCommand verbs; contract in
// referee_core.h). Each order is checked first and changes nothing when it
// is rejected.
#include <sstream>

#include "referee/rules/referee_core.h"

namespace legged::referee {

namespace {

OrderAnswer applied(std::string detail, std::vector<int> robots = {}) {
  OrderAnswer a;
  a.applied = true;
  a.detail = std::move(detail);
  a.robots = std::move(robots);
  return a;
}

OrderAnswer rejected(std::string reason) {
  OrderAnswer a;
  a.applied = false;
  a.detail = std::move(reason);
  return a;
}

std::string score_text(const GameState& g) {
  return std::to_string(g.teams[0].score) + "-" + std::to_string(g.teams[1].score);
}

}  // namespace

OrderAnswer RefereeCore::apply(const RefereeOrder& order, RefereeStep* out) {
  const std::string& verb = order.verb;
  const std::vector<std::string>& args = order.args;
  if (order.command_id.empty()) return rejected("bad arguments: the command has no id");

  // "red", "blue" or a team's config name (ambiguous when both teams share it).
  std::string team_error;
  auto parse_team = [&](const std::string& s) -> std::optional<TeamColour> {
    if (s == "red") return TeamColour::kRed;
    if (s == "blue") return TeamColour::kBlue;
    const bool red = s == state_.teams[0].name, blue = s == state_.teams[1].name;
    if (red && blue) {
      team_error = "unknown robot: team " + s + " names both teams; say red or blue";
    } else if (red || blue) {
      return red ? TeamColour::kRed : TeamColour::kBlue;
    } else {
      team_error = "unknown robot: no team " + s + " (red, blue, " + state_.teams[0].name + " or " +
                   state_.teams[1].name + ")";
    }
    return std::nullopt;
  };
  auto parse_robot = [&](std::optional<int>* wire) -> std::string {
    if (args.size() != 2) return "bad arguments: " + verb + " takes <team> <player>";
    int w = 0;
    if (std::string e = resolve_robot(args[0], args[1], &w); !e.empty()) return e;
    *wire = w;
    return "";
  };
  const bool finished = phase_ == Phase::kFinished;
  const bool playing = phase_ == Phase::kPlaying || phase_ == Phase::kGoalCelebration;
  const std::string illegal = "illegal in this state (" + std::string(play_state_name(state_.state)) +
                              (state_.paused ? ", paused" : "") + "): ";

  if (verb == "status") {
    if (!args.empty()) return rejected("bad arguments: status takes none");
    std::ostringstream s;
    s << play_state_name(state_.state) << (state_.paused ? " (paused)" : "") << ", half " << state_.half << ", "
      << static_cast<double>(half_remaining_ticks_) * kTickS << " s left, " << state_.teams[0].name << " "
      << score_text(state_) << " " << state_.teams[1].name;
    return applied(s.str());
  }
  if (verb == "pause" || verb == "resume") {
    if (!args.empty()) return rejected("bad arguments: " + verb + " takes none");
    const bool pause = verb == "pause";
    if (finished) return rejected(illegal + "the match is over");
    if (state_.paused == pause) return rejected(illegal + (pause ? "already paused" : "not paused"));
    state_.paused = pause;
    ControlRequest c;
    c.kind = pause ? ControlKind::kPause : ControlKind::kResume;
    control(out, c);
    emit(out, pause ? RefereeEventType::kPaused : RefereeEventType::kResumed, pause ? "the referee stops the game" : "the referee restarts the game", {},
         std::nullopt);
    return applied(pause ? "paused at tick " + std::to_string(tick_) : "resumed at tick " + std::to_string(tick_));
  }
  if (verb == "goal") {
    if (args.size() != 1) return rejected("bad arguments: goal takes <team>");
    const auto team = parse_team(args[0]);
    if (!team) return rejected(team_error);
    if (!playing) return rejected(illegal + "goals count only while playing");
    score(*team, "by the referee's decision", out);
    if (half_remaining_ticks_ > 0) enter(Phase::kGoalCelebration, out);
    return applied("goal for " + std::string(team_colour_name(*team)) + ": " + score_text(state_));
  }
  if (verb == "penalize" || verb == "unpenalize") {
    std::optional<int> wire;
    if (std::string e = parse_robot(&wire); !e.empty()) return rejected(e);
    const std::string name = RobotId::from_wire(static_cast<uint32_t>(*wire))->name();
    if (finished) return rejected(illegal + "the match is over");
    if (verb == "penalize") {
      if (penalized(*wire)) return rejected(illegal + name + " is already penalized");
      penalize(*wire, order.reason.empty() ? "by the referee" : order.reason, out);
      return applied(name + " penalized", {*wire});
    }
    if (!penalized(*wire)) return rejected(illegal + name + " is not penalized");
    unpenalize(*wire, "by the referee", out);
    return applied(name + " unpenalized", {*wire});
  }
  if (verb == "robot_lost") {
    std::optional<int> wire;
    if (std::string e = parse_robot(&wire); !e.empty()) return rejected(e);
    if (finished) return rejected(illegal + "the match is over");
    lose(*wire, order.reason.empty() ? "its process ended" : order.reason, out);
    return applied(RobotId::from_wire(static_cast<uint32_t>(*wire))->name() + " lost", {*wire});
  }
  if (verb == "state") {
    if (args.size() != 1) return rejected("bad arguments: state takes initial|ready|set|playing|finished");
    return apply_state(args[0], out);
  }
  if (verb == "dropball") {
    if (!args.empty()) return rejected("bad arguments: dropball takes none");
    if (phase_ != Phase::kPlaying) return rejected(illegal + "a drop ball needs the clock running");
    drop_ball(ball_m_, "by the referee", out);
    return applied("ball dropped");
  }
  if (verb == "kickoff") {
    if (args.size() != 1) return rejected("bad arguments: kickoff takes <team>");
    const auto team = parse_team(args[0]);
    if (!team) return rejected(team_error);
    if (finished) return rejected(illegal + "the match is over");
    if (phase_ == Phase::kHalfTimeBreak) emit(out, RefereeEventType::kSecondHalf, "second half", {}, std::nullopt);
    state_.kickoff_team = *team;
    enter_ready(out);
    return applied(std::string(team_colour_name(*team)) + " kicks off");
  }
  if (verb == "place") return apply_place(order, out);
  return rejected("unknown verb: " + verb +
                  " (pause, resume, goal, penalize, unpenalize, state, dropball, kickoff, place, status, robot_lost)");
}

OrderAnswer RefereeCore::apply_state(const std::string& target, RefereeStep* out) {
  const Phase from = phase_;
  const std::string illegal =
      "illegal in this state: " + std::string(play_state_name(state_.state)) + " cannot go to " + target;
  if (from == Phase::kFinished) return rejected(illegal);
  if (target == "initial") {
    if (from != Phase::kReady && from != Phase::kSet) return rejected(illegal);
    start_requested_ = false;
    enter(Phase::kInitial, out);
  } else if (target == "ready") {
    if (from == Phase::kReady) return rejected(illegal);
    if (from == Phase::kHalfTimeBreak) emit(out, RefereeEventType::kSecondHalf, "second half", {}, std::nullopt);
    enter_ready(out);
  } else if (target == "set") {
    if (from != Phase::kReady) return rejected(illegal);
    enter(Phase::kSet, out);
  } else if (target == "playing") {
    if (from != Phase::kSet) return rejected(illegal);
    enter(Phase::kPlaying, out);
  } else if (target == "finished") {
    finish(out);
    return applied("finished: " + score_text(state_));
  } else {
    return rejected("bad arguments: state takes initial|ready|set|playing|finished, not " + target);
  }
  emit(out, RefereeEventType::kState, std::string("the referee sets ") + play_state_name(state_.state), {}, std::nullopt);
  return applied(std::string("state ") + play_state_name(state_.state));
}

}  // namespace legged::referee
