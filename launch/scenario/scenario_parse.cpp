#include "launch/scenario/scenario_parse.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "launch/fault_schedule.h"

namespace legged::launch::scenario {

int64_t ticks_of_s(double s) { return s <= 0.0 ? 0 : static_cast<int64_t>(std::llround(s / 0.04)); }

namespace {

// The first error wins; every reader returns early once one is set.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  static int line(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 1; }
  void fail(const YAML::Node& n, const std::string& what) {
    if (error_.empty()) error_ = file_ + ":" + std::to_string(line(n)) + ": " + what;
  }
  const std::string& file() const { return file_; }

  // Every key of map `n` must be in `allowed`.
  bool keys(const YAML::Node& n, const std::string& where, const std::set<std::string>& allowed) {
    if (!n.IsMap()) {
      fail(n, where + ": expected a mapping");
      return false;
    }
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, where + "." + k + ": unknown key (keys: " + list + ")");
        return false;
      }
    }
    return true;
  }
  double number(const YAML::Node& n, const std::string& what) {
    try {
      const double v = n.as<double>();
      if (std::isfinite(v)) return v;
    } catch (const YAML::Exception&) {
    }
    fail(n, what + ": expected a number");
    return 0.0;
  }
  int64_t integer(const YAML::Node& n, const std::string& what, int64_t lo, int64_t hi) {
    try {
      const int64_t v = n.as<int64_t>();
      if (v >= lo && v <= hi) return v;
    } catch (const YAML::Exception&) {
    }
    fail(n, what + ": expected a whole number in " + std::to_string(lo) + ".." + std::to_string(hi));
    return lo;
  }
  std::string text(const YAML::Node& n, const std::string& what) {
    if (n.IsScalar()) return n.as<std::string>();
    fail(n, what + ": expected a string");
    return "";
  }
  RefereeEventType event_type(const YAML::Node& n, const std::string& what) {
    const std::string v = text(n, what);
    if (failed()) return RefereeEventType::kKickoff;
    if (const auto t = referee_event_type_from_name(v)) return *t;
    fail(n, what + ": " + v + " is not a referee event type");
    return RefereeEventType::kKickoff;
  }
  bool boolean(const YAML::Node& n, const std::string& what) {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, what + ": expected true or false");
      return false;
    }
  }
  double seconds(const YAML::Node& n, const std::string& what) {
    const double v = number(n, what);
    if (!failed() && !(v >= 0.0 && v <= 86400.0)) fail(n, what + ": seconds must be in 0..86400");
    return v;
  }
  std::string one_of(const YAML::Node& n, const std::string& what, const std::set<std::string>& allowed) {
    const std::string v = text(n, what);
    if (!failed() && !allowed.count(v)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(n, what + ": " + v + " is not one of " + list);
    }
    return v;
  }
  TeamColour team(const YAML::Node& n, const std::string& what) {
    return one_of(n, what, {"red", "blue"}) == "blue" ? TeamColour::kBlue : TeamColour::kRed;
  }
  RobotId robot(const YAML::Node& n, const std::string& what) {
    const std::string v = text(n, what);
    for (int w = 0; w < kMaxRobots; ++w) {
      if (RobotId::from_wire(static_cast<uint32_t>(w))->name() == v) return *RobotId::from_wire(static_cast<uint32_t>(w));
    }
    if (!failed()) fail(n, what + ": " + v + " is not a robot (red-1 .. red-3, blue-1 .. blue-3)");
    return RobotId{};
  }
  Span span(const YAML::Node& n, const std::string& what) {
    if (!n.IsSequence() || n.size() != 2) {
      fail(n, what + ": expected [low_m, high_m]");
      return {};
    }
    Span s{number(n[0], what), number(n[1], what)};
    if (!failed() && s.lo_m > s.hi_m) fail(n, what + ": low_m above high_m");
    return s;
  }

  EventMatcher matcher(const YAML::Node& n, const std::string& where) {
    EventMatcher m;
    if (n.IsScalar()) {
      m.type = event_type(n, where);
      return m;
    }
    if (!keys(n, where, {"type", "team", "robot", "detail_contains", "id"})) return m;
    if (!n["type"]) fail(n, where + ": type is required");
    if (n["type"]) m.type = event_type(n["type"], where + ".type");
    if (n["team"]) m.team = team(n["team"], where + ".team");
    if (n["robot"]) m.robot = robot(n["robot"], where + ".robot");
    if (n["detail_contains"]) m.detail_contains = text(n["detail_contains"], where + ".detail_contains");
    if (n["id"]) m.command_id = text(n["id"], where + ".id");
    return m;
  }

  Condition condition(const YAML::Node& n, const std::string& where);
  Action action(const YAML::Node& n, const std::string& where, int index);
  Step step(const YAML::Node& n, const std::string& where);

 private:
  std::string file_;
  std::string error_;
};

Condition Reader::condition(const YAML::Node& n, const std::string& where) {
  Condition c;
  c.line = line(n);
  if (!n.IsMap() || n.size() != 1) {
    fail(n, where + ": a condition is a mapping with one key (score, state, ball_in, event, ...)");
    return c;
  }
  const std::string k = n.begin()->first.as<std::string>();
  const YAML::Node v = n.begin()->second;
  const std::string w = where + "." + k;
  if (k == "score") {
    c.kind = ConditionKind::kScore;
    if (!v.IsSequence() || v.size() != 2) {
      fail(v, w + ": expected [red, blue]");
    } else {
      c.score[0] = static_cast<int>(integer(v[0], w, 0, 1000));
      c.score[1] = static_cast<int>(integer(v[1], w, 0, 1000));
    }
  } else if (k == "state") {
    c.kind = ConditionKind::kState;
    const std::string s = one_of(v, w, {"initial", "ready", "set", "playing", "finished"});
    const PlayState all[] = {PlayState::kInitial, PlayState::kReady, PlayState::kSet, PlayState::kPlaying,
                             PlayState::kFinished};
    const char* names[] = {"initial", "ready", "set", "playing", "finished"};
    for (int i = 0; i < 5; ++i) {
      if (s == names[i]) c.state = all[i];
    }
  } else if (k == "half") {
    c.kind = ConditionKind::kHalf;
    c.half = static_cast<int>(integer(v, w, 1, 2));
  } else if (k == "paused") {
    c.kind = ConditionKind::kPaused;
    c.flag = boolean(v, w);
  } else if (k == "kickoff") {
    c.kind = ConditionKind::kKickoff;
    c.team = team(v, w);
  } else if (k == "attacks_yellow") {
    c.kind = ConditionKind::kAttacksYellow;
    c.team = team(v, w);
  } else if (k == "penalized" || k == "not_penalized") {
    c.kind = ConditionKind::kPenalized;
    c.flag = k == "penalized";
    c.robot = robot(v, w);
  } else if (k == "ball_in" || k == "robot_in") {
    c.kind = k == "ball_in" ? ConditionKind::kBallIn : ConditionKind::kRobotIn;
    if (!keys(v, w, k == "ball_in" ? std::set<std::string>{"x_m", "y_m"} : std::set<std::string>{"robot", "x_m", "y_m"}))
      return c;
    c.x = v["x_m"] ? span(v["x_m"], w + ".x_m") : Span{-100.0, 100.0};
    c.y = v["y_m"] ? span(v["y_m"], w + ".y_m") : Span{-100.0, 100.0};
    if (k == "robot_in") {
      if (!v["robot"]) fail(v, w + ": robot is required");
      else c.robot = robot(v["robot"], w + ".robot");
    }
  } else if (k == "ball_in_goal") {
    c.kind = ConditionKind::kBallInGoal;
    const std::string g = one_of(v, w, {"yellow", "blue", "none"});
    if (g != "none") c.goal = g == "yellow" ? GoalColour::kYellow : GoalColour::kBlue;
  } else if (k == "robot_at") {
    c.kind = ConditionKind::kRobotAt;
    if (!keys(v, w, {"robot", "x_m", "y_m", "within_m"})) return c;
    for (const char* req : {"robot", "x_m", "y_m", "within_m"}) {
      if (!v[req]) fail(v, w + ": " + req + " is required");
    }
    if (failed()) return c;
    c.robot = robot(v["robot"], w + ".robot");
    c.x_m = number(v["x_m"], w + ".x_m");
    c.y_m = number(v["y_m"], w + ".y_m");
    c.within_m = number(v["within_m"], w + ".within_m");
  } else if (k == "distance") {
    c.kind = ConditionKind::kDistance;
    if (!keys(v, w, {"from", "to", "below_m", "above_m"})) return c;
    if (!v["from"] || !v["to"]) return fail(v, w + ": from and to are required"), c;
    c.robot = robot(v["from"], w + ".from");
    if (!(v["to"].IsScalar() && v["to"].as<std::string>() == "ball")) c.other = robot(v["to"], w + ".to");
    if (v["below_m"]) c.below_m = number(v["below_m"], w + ".below_m");
    if (v["above_m"]) c.above_m = number(v["above_m"], w + ".above_m");
    if (!c.below_m && !c.above_m) fail(v, w + ": below_m or above_m is required");
  } else if (k == "pose_error") {
    c.kind = ConditionKind::kPoseError;
    if (!keys(v, w, {"robot", "below_m"})) return c;
    if (!v["robot"] || !v["below_m"]) return fail(v, w + ": robot and below_m are required"), c;
    c.robot = robot(v["robot"], w + ".robot");
    c.below_m = number(v["below_m"], w + ".below_m");
  } else if (k == "event" || k == "no_event") {
    c.kind = k == "event" ? ConditionKind::kEvent : ConditionKind::kNoEvent;
    if (v.IsMap() && v["since_start"]) {
      c.since_start = boolean(v["since_start"], w + ".since_start");
      YAML::Node copy = YAML::Clone(v);
      copy.remove("since_start");
      c.event = matcher(copy, w);
    } else {
      c.event = matcher(v, w);
    }
  } else if (k == "clock_s") {
    c.kind = ConditionKind::kClock;
    if (!keys(v, w, {"below", "above"})) return c;
    if (v["below"]) c.below_m = seconds(v["below"], w + ".below");
    if (v["above"]) c.above_m = seconds(v["above"], w + ".above");
    if (!c.below_m && !c.above_m) fail(v, w + ": below or above is required");
  } else if (k == "answer") {
    c.kind = ConditionKind::kAnswer;
    if (!keys(v, w, {"id", "applied", "detail_contains"})) return c;
    if (!v["id"] || !v["applied"]) return fail(v, w + ": id and applied are required"), c;
    c.event.command_id = text(v["id"], w + ".id");
    c.flag = boolean(v["applied"], w + ".applied");
    if (v["detail_contains"]) c.event.detail_contains = text(v["detail_contains"], w + ".detail_contains");
  } else {
    fail(n, w + ": unknown condition (score, state, half, paused, kickoff, attacks_yellow, penalized, "
                "not_penalized, ball_in, ball_in_goal, robot_in, robot_at, distance, pose_error, event, "
                "no_event, answer, clock_s)");
  }
  return c;
}

// A `legged ref` command line split on spaces ("penalize blue 2").
std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

Action Reader::action(const YAML::Node& n, const std::string& where, int index) {
  Action a;
  a.line = line(n);
  // Command ids are at most 64 characters on the wire: the file's stem, cut, keeps them short and distinct
  // within one file (a scenario's commands all go to its own match).
  a.id = "scenario:" + std::filesystem::path(file_).stem().string().substr(0, 40) + ":" + std::to_string(a.line) +
         ":" + std::to_string(index);
  if (!n.IsMap() || n.size() == 0) {
    fail(n, where + ": an action is a mapping (ref, place_ball, place_robot, pause, resume, kill, stop, restart)");
    return a;
  }
  const std::string k = n.begin()->first.as<std::string>();
  const YAML::Node v = n.begin()->second;
  const std::string w = where + "." + k;
  auto extras = [&](std::set<std::string> allowed) {
    allowed.insert(k);
    keys(n, where, allowed);
  };
  if (k == "ref") {
    extras({"id", "reason"});
    const std::vector<std::string> ws = words(text(v, w));
    if (!failed() && ws.empty()) fail(v, w + ": the command is empty");
    if (failed()) return a;
    a.verb = ws[0];
    a.args.assign(ws.begin() + 1, ws.end());
    if (n["id"]) a.id = text(n["id"], where + ".id");
    if (n["reason"]) a.reason = text(n["reason"], where + ".reason");
  } else if (k == "place_ball") {
    extras({"id"});
    if (!v.IsSequence() || v.size() != 2) return fail(v, w + ": expected [x_m, y_m]"), a;
    a.verb = "place";
    a.args = {"ball", v[0].as<std::string>(), v[1].as<std::string>()};
    number(v[0], w);
    number(v[1], w);
    if (n["id"]) a.id = text(n["id"], where + ".id");
  } else if (k == "place_robot") {
    extras({"id"});
    if (!keys(v, w, {"robot", "x_m", "y_m", "heading_rad"})) return a;
    for (const char* req : {"robot", "x_m", "y_m", "heading_rad"}) {
      if (!v[req]) return fail(v, w + ": " + std::string(req) + " is required"), a;
    }
    const RobotId id = robot(v["robot"], w + ".robot");
    for (const char* num : {"x_m", "y_m", "heading_rad"}) number(v[num], w + "." + num);
    a.verb = "place";
    a.args = {team_colour_name(id.team), std::to_string(id.player), v["x_m"].as<std::string>(),
              v["y_m"].as<std::string>(), v["heading_rad"].as<std::string>()};
    if (n["id"]) a.id = text(n["id"], where + ".id");
  } else if (k == "pause" || k == "resume") {
    extras({"id"});
    if (!boolean(v, w) && !failed()) fail(v, w + ": write " + k + ": true");
    a.verb = k;
    if (n["id"]) a.id = text(n["id"], where + ".id");
  } else if (k == "kill" || k == "restart") {
    extras({});
    a.kind = ActionKind::kKill;
    a.process = text(v, w);
    if (!failed() && !is_match_process(a.process)) fail(v, w + ": " + a.process + " is not a match process (worldsim, referee, red-1 .. blue-3)");
  } else if (k == "stop") {
    extras({"ms"});
    a.kind = ActionKind::kStop;
    a.process = text(v, w);
    if (!failed() && !is_match_process(a.process)) fail(v, w + ": " + a.process + " is not a match process (worldsim, referee, red-1 .. blue-3)");
    if (!n["ms"]) return fail(n, where + ": stop needs ms (wall milliseconds before SIGCONT)"), a;
    a.stop_ms = static_cast<int>(integer(n["ms"], where + ".ms", 1, kMaxFreezeMs));
  } else {
    fail(n, w + ": unknown action (ref, place_ball, place_robot, pause, resume, kill, stop, restart)");
  }
  return a;
}

// Ids travel in RefereeCommand.command_id (64 characters at most).
void check_id(Reader& r, const YAML::Node& n, const Action& a, const std::string& where) {
  if (!r.failed() && (a.id.empty() || a.id.size() > 64)) r.fail(n, where + ".id: 1 to 64 characters");
}

Step Reader::step(const YAML::Node& n, const std::string& where) {
  Step s;
  s.line = line(n);
  if (!keys(n, where, {"name", "at_tick", "at_s", "after_ticks", "after_s", "when", "on_event", "timeout_s", "expect",
                       "do", "never", "for_s"}))
    return s;
  if (n["name"]) s.name = text(n["name"], where + ".name");
  int triggers = 0;
  for (const char* t : {"at_tick", "at_s", "after_ticks", "after_s", "when", "on_event"}) triggers += n[t] ? 1 : 0;
  if (triggers > 1) return fail(n, where + ": at most one trigger (at_tick, at_s, after_ticks, after_s, when, on_event)"), s;
  if (n["at_tick"]) {
    s.trigger = TriggerKind::kAtTick;
    s.ticks = integer(n["at_tick"], where + ".at_tick", 0, kMaxFaultTick);
  } else if (n["at_s"]) {
    s.trigger = TriggerKind::kAtTick;
    s.ticks = ticks_of_s(seconds(n["at_s"], where + ".at_s"));
  } else if (n["after_ticks"]) {
    s.trigger = TriggerKind::kAfterTicks;
    s.ticks = integer(n["after_ticks"], where + ".after_ticks", 0, kMaxFaultTick);
  } else if (n["after_s"]) {
    s.trigger = TriggerKind::kAfterTicks;
    s.ticks = ticks_of_s(seconds(n["after_s"], where + ".after_s"));
  } else if (n["when"]) {
    s.trigger = TriggerKind::kWhen;
    if (!n["when"].IsSequence()) return fail(n["when"], where + ".when: expected a list of conditions"), s;
    for (size_t i = 0; i < n["when"].size(); ++i) s.when.push_back(condition(n["when"][i], where + ".when"));
  } else if (n["on_event"]) {
    s.trigger = TriggerKind::kWhen;
    Condition c;
    c.kind = ConditionKind::kEvent;
    c.line = line(n["on_event"]);
    c.event = matcher(n["on_event"], where + ".on_event");
    s.when.push_back(c);
  }
  s.timeout_ticks = ticks_of_s(30.0);
  if (n["timeout_s"]) {
    if (s.trigger != TriggerKind::kWhen) return fail(n["timeout_s"], where + ".timeout_s: only with when or on_event"), s;
    s.timeout_ticks = ticks_of_s(seconds(n["timeout_s"], where + ".timeout_s"));
  }
  if (n["expect"]) {
    if (!n["expect"].IsSequence()) return fail(n["expect"], where + ".expect: expected a list of conditions"), s;
    for (size_t i = 0; i < n["expect"].size(); ++i) s.expect.push_back(condition(n["expect"][i], where + ".expect"));
  }
  if (n["do"]) {
    if (!n["do"].IsSequence()) return fail(n["do"], where + ".do: expected a list of actions"), s;
    for (size_t i = 0; i < n["do"].size(); ++i) {
      s.actions.push_back(action(n["do"][i], where + ".do", static_cast<int>(i)));
      check_id(*this, n["do"][i], s.actions.back(), where + ".do");
    }
  }
  if (n["never"] || n["for_s"]) {
    if (!n["never"] || !n["for_s"]) return fail(n, where + ": never and for_s go together"), s;
    if (!n["never"].IsSequence()) return fail(n["never"], where + ".never: expected a list of events"), s;
    for (size_t i = 0; i < n["never"].size(); ++i) s.never.push_back(matcher(n["never"][i], where + ".never"));
    s.span_ticks = ticks_of_s(seconds(n["for_s"], where + ".for_s"));
  }
  return s;
}

}  // namespace

Expected<Scenario> parse_scenario(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return Status::Error(name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  Reader r(name);
  Scenario sc;
  sc.file = name;
  if (!root || root.IsNull()) return Status::Error(name + ":1: the file is empty");
  if (!r.keys(root, "scenario", {"name", "description", "match", "place", "steps", "end", "wall_timeout_s"}))
    return Status::Error(r.error());
  if (!root["name"]) r.fail(root, "name is required");
  if (!root["steps"]) r.fail(root, "steps is required");
  if (r.failed()) return Status::Error(r.error());
  sc.name = r.text(root["name"], "name");
  if (root["description"]) sc.description = r.text(root["description"], "description");
  if (const YAML::Node m = root["match"]) {
    if (r.keys(m, "match", {"home", "away", "half_s", "seed", "camera", "legs", "teamcomm", "restart", "manual",
                            "in_process"})) {
      if (m["home"]) sc.match.home = r.text(m["home"], "match.home");
      if (m["away"]) sc.match.away = r.text(m["away"], "match.away");
      if (m["half_s"]) sc.match.half_s = r.seconds(m["half_s"], "match.half_s");
      if (m["seed"]) sc.match.seed = static_cast<uint64_t>(r.integer(m["seed"], "match.seed", 0, INT64_MAX));
      if (m["camera"]) sc.match.camera = r.one_of(m["camera"], "match.camera", {"image", "blobs"});
      if (m["legs"]) sc.match.legs = r.one_of(m["legs"], "match.legs", {"on", "off"});
      if (m["teamcomm"]) sc.match.teamcomm = r.one_of(m["teamcomm"], "match.teamcomm", {"on", "off"});
      if (m["restart"]) sc.match.restart = r.one_of(m["restart"], "match.restart", {"on-failure", "never"});
      if (m["manual"]) sc.match.manual = r.boolean(m["manual"], "match.manual");
      if (m["in_process"]) sc.match.in_process = r.boolean(m["in_process"], "match.in_process");
      if (!r.failed() && !(sc.match.half_s > 0.0)) r.fail(m["half_s"], "match.half_s: must be positive");
    }
  }
  if (const YAML::Node p = root["place"]) {
    if (!p.IsSequence()) {
      r.fail(p, "place: expected a list of place_ball / place_robot actions");
    } else {
      for (size_t i = 0; i < p.size(); ++i) {
        Action a = r.action(p[i], "place", static_cast<int>(i));
        if (!r.failed() && a.verb != "place") r.fail(p[i], "place: only place_ball and place_robot belong here");
        sc.place.push_back(a);
      }
    }
  }
  const YAML::Node steps = root["steps"];
  if (!r.failed() && (!steps.IsSequence() || steps.size() == 0)) r.fail(steps, "steps: expected a list of steps");
  for (size_t i = 0; !r.failed() && i < steps.size(); ++i) {
    sc.steps.push_back(r.step(steps[i], "steps[" + std::to_string(i) + "]"));
  }
  if (root["end"] && !r.failed()) {
    sc.end = r.one_of(root["end"], "end", {"finish", "whistle"}) == "whistle" ? EndKind::kWhistle : EndKind::kFinish;
  }
  if (root["wall_timeout_s"] && !r.failed()) {
    sc.wall_timeout_s = r.seconds(root["wall_timeout_s"], "wall_timeout_s");
    if (!r.failed() && sc.wall_timeout_s < 1.0) r.fail(root["wall_timeout_s"], "wall_timeout_s: at least 1");
  }
  if (r.failed()) return Status::Error(r.error());
  if (sc.match.in_process) {
    // An in-process match has no processes to kill, restart or stop.
    for (const Step& st : sc.steps) {
      for (const Action& a : st.actions) {
        if (a.kind == ActionKind::kRef) continue;
        return Status::Error(name + ":" + std::to_string(a.line) +
                             ": kill, restart and stop need processes; match.in_process runs none");
      }
    }
  }
  return sc;
}

Expected<Scenario> load_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::Error(path + ":1: cannot read the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scenario(ss.str(), path);
}

}  // namespace legged::launch::scenario
