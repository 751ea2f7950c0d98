// Robot identity: a team colour (red or blue, the uniform) and a player
// number 1..3. On the wire a robot is robot_id = team * 3 + (player - 1),
// so ids are 0..5: red 1..3 are 0..2, blue 1..3 are 3..5.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace legged {

enum class TeamColour : uint8_t { kRed = 0, kBlue = 1 };

constexpr int kPlayersPerTeam = 3;
constexpr int kMaxRobots = 2 * kPlayersPerTeam;

inline const char* team_colour_name(TeamColour t) {
  return t == TeamColour::kRed ? "red" : "blue";
}
inline std::optional<TeamColour> parse_team_colour(std::string_view s) {
  if (s == "red") return TeamColour::kRed;
  if (s == "blue") return TeamColour::kBlue;
  return std::nullopt;
}
inline TeamColour other_team(TeamColour t) {
  return t == TeamColour::kRed ? TeamColour::kBlue : TeamColour::kRed;
}

struct RobotId {
  TeamColour team = TeamColour::kRed;
  int player = 1;  // 1..3

  uint16_t wire() const {
    return static_cast<uint16_t>(static_cast<int>(team) * kPlayersPerTeam + (player - 1));
  }
  static std::optional<RobotId> from_wire(uint32_t id) {
    if (id >= static_cast<uint32_t>(kMaxRobots)) return std::nullopt;
    return RobotId{static_cast<TeamColour>(id / kPlayersPerTeam),
                   static_cast<int>(id % kPlayersPerTeam) + 1};
  }
  std::string name() const { return std::string(team_colour_name(team)) + "-" + std::to_string(player); }
  bool operator==(const RobotId& o) const { return team == o.team && player == o.player; }
};

}  // namespace legged
