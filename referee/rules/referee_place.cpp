// RefereeCore's `place` orders (contract in referee_core.h): the seed's
// referee putting the ball or a robot down by hand, applied through one
// kPlaceBall or kPlaceRobot control. Checked first; a rejected order
// changes nothing.
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "referee/rules/referee_core.h"

namespace legged::referee {

namespace {

// A finite number written out in full ("0.5", "-1e-1"), or nullopt.
std::optional<double> parse_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

OrderAnswer answer(bool applied, std::string detail, std::vector<int> robots = {}) {
  OrderAnswer a;
  a.applied = applied;
  a.detail = std::move(detail);
  a.robots = std::move(robots);
  return a;
}

}  // namespace

std::string RefereeCore::resolve_robot(const std::string& team, const std::string& player, int* wire) const {
  std::optional<TeamColour> colour;
  if (team == "red" || team == "blue") {
    colour = team == "red" ? TeamColour::kRed : TeamColour::kBlue;
  } else {
    const bool red = team == state_.teams[0].name, blue = team == state_.teams[1].name;
    if (red && blue) return "unknown robot: team " + team + " names both teams; say red or blue";
    if (!red && !blue) {
      return "unknown robot: no team " + team + " (red, blue, " + state_.teams[0].name + " or " +
             state_.teams[1].name + ")";
    }
    colour = red ? TeamColour::kRed : TeamColour::kBlue;
  }
  if (player.size() != 1 || player[0] < '1' || player[0] > '0' + kPlayersPerTeam) {
    return "unknown robot: player " + player + " (players are 1.." + std::to_string(kPlayersPerTeam) + ")";
  }
  *wire = RobotId{*colour, player[0] - '0'}.wire();
  return "";
}

OrderAnswer RefereeCore::apply_place(const RefereeOrder& order, RefereeStep* out) {
  const std::vector<std::string>& args = order.args;
  const char* usage = "bad arguments: place takes ball X_M Y_M or <team> <player> X_M Y_M HEADING_RAD";
  const bool ball = !args.empty() && args[0] == "ball";
  if (ball ? args.size() != 3 : args.size() != 5) return answer(false, usage);
  const size_t first = ball ? 1 : 2;
  std::vector<double> v;
  for (size_t i = first; i < args.size(); ++i) {
    const auto x = parse_number(args[i]);
    if (!x) return answer(false, std::string(usage) + " (" + args[i] + " is not a number)");
    v.push_back(*x);
  }
  const double hx = field_.half_length_m(), hy = field_.half_width_m();
  if (std::abs(v[0]) > hx || std::abs(v[1]) > hy) {
    std::ostringstream s;
    s << "bad arguments: (" << v[0] << ", " << v[1] << ") is off the field (|x| <= " << hx << ", |y| <= " << hy
      << " m)";
    return answer(false, s.str());
  }
  std::optional<int> wire;
  if (!ball) {
    int w = 0;
    if (std::string e = resolve_robot(args[0], args[1], &w); !e.empty()) return answer(false, e);
    wire = w;
  }
  const std::string illegal = "illegal in this state (" + std::string(play_state_name(state_.state)) + "): ";
  if (phase_ == Phase::kFinished) return answer(false, illegal + "the match is over");
  std::ostringstream d;
  ControlRequest c;
  if (ball) {
    c.kind = ControlKind::kPlaceBall;
    c.pose = Pose2D{v[0], v[1], 0.0};
    ball_anchor_m_ = Vec2{v[0], v[1]};  // a placed ball starts its stuck-ball count afresh
    ball_still_ticks_ = 0;
    d << "ball placed at (" << v[0] << ", " << v[1] << ")";
  } else {
    const std::string name = RobotId::from_wire(static_cast<uint32_t>(*wire))->name();
    if (penalized(*wire) || lost_[*wire]) return answer(false, illegal + name + " is off the field");
    c.kind = ControlKind::kPlaceRobot;
    c.robot_wire_id = *wire;
    c.pose = Pose2D{v[0], v[1], normalize_angle_rad(v[2])};
    d << name << " placed at (" << v[0] << ", " << v[1] << ") heading " << c.pose.heading_rad << " rad";
  }
  control(out, c);
  std::vector<int> robots;
  if (wire) robots.push_back(*wire);
  emit(out, RefereeEventType::kPlaced, d.str() + " by the referee", robots, std::nullopt);
  return answer(true, d.str(), robots);
}

}  // namespace legged::referee
