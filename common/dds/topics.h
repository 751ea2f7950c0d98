// Topic names and the XML QoS profile of each (DESIGN section 6). The QoS
// itself lives in configs/dds/*.xml; code refers to it only by these names.
#pragma once

#include <string>

#include "common/core/robot_id.h"

namespace legged::dds {

struct TopicSpec {
  const char* name;
  const char* writer_profile;
  const char* reader_profile;
};

inline constexpr TopicSpec kSensorFrame{"legged/SensorFrame", "sensor_frame_writer", "sensor_frame_reader"};
inline constexpr TopicSpec kActuatorCommand{"legged/ActuatorCommand", "actuator_command_writer",
                                            "actuator_command_reader"};
inline constexpr TopicSpec kWorldTruth{"legged/WorldTruth", "world_truth_writer", "world_truth_reader"};
inline constexpr TopicSpec kGameState{"legged/GameState", "game_state_writer", "game_state_reader"};
inline constexpr TopicSpec kWorldControl{"legged/WorldControl", "world_control_writer", "world_control_reader"};
inline constexpr TopicSpec kRefereeCommand{"legged/RefereeCommand", "referee_command_writer",
                                           "referee_command_reader"};
inline constexpr TopicSpec kRefereeEvent{"legged/RefereeEvent", "referee_event_writer", "referee_event_reader"};
inline constexpr TopicSpec kRobotStatus{"legged/RobotStatus", "robot_status_writer", "robot_status_reader"};
// The tournament referee's state (idl/tournament.idl), on the tournament's
// own domain: reliable, transient local, keep last 1.
inline constexpr TopicSpec kTournamentState{"legged/TournamentState", "tournament_state_writer",
                                            "tournament_state_reader"};

// One SensorFrame topic per robot: each robot's reader sees only its own
// frames, and the unkeyed topic can use data-sharing delivery.
inline std::string sensor_frame_topic(RobotId id) { return std::string(kSensorFrame.name) + "/" + id.name(); }

// One TeamMessage topic per team, so a robot hears only its own team.
inline std::string team_message_topic(TeamColour team) {
  return std::string("legged/TeamMessage/") + team_colour_name(team);
}
inline constexpr const char* kTeamMessageWriterProfile = "team_message_writer";
inline constexpr const char* kTeamMessageReaderProfile = "team_message_reader";

}  // namespace legged::dds
