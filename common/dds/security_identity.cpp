#include "common/dds/security_identity.h"

#include "common/dds/topics.h"

namespace legged::dds {

std::string SecurityIdentity::name() const {
  switch (role) {
    case SecurityRole::kWorld: return "world";
    case SecurityRole::kReferee: return "referee";
    case SecurityRole::kRobot: return "robot-" + (robot ? robot->name() : std::string("?"));
    case SecurityRole::kOperator: return "operator";
    case SecurityRole::kTournament: return "tournament";
    case SecurityRole::kMonitor: return "monitor";
    case SecurityRole::kScenario: return "scenario";
  }
  return "?";
}

std::vector<SecurityIdentity> all_identities() {
  std::vector<SecurityIdentity> out{SecurityIdentity::world(), SecurityIdentity::referee()};
  for (uint32_t w = 0; w < static_cast<uint32_t>(kMaxRobots); ++w) out.push_back(SecurityIdentity::of_robot(*RobotId::from_wire(w)));
  out.push_back(SecurityIdentity::operator_());
  out.push_back(SecurityIdentity::tournament());
  out.push_back(SecurityIdentity::monitor());
  out.push_back(SecurityIdentity::scenario());
  return out;
}

Expected<SecurityIdentity> parse_identity(const std::string& name) {
  std::string known;
  for (const auto& id : all_identities()) {
    if (id.name() == name) return id;
    known += (known.empty() ? "" : ", ") + id.name();
  }
  return Status::Error("identity '" + name + "' is unknown (known: " + known + ")");
}

std::string robot_partition(RobotId id) { return id.name(); }

std::vector<std::string> all_robot_partitions() {
  std::vector<std::string> out;
  for (uint32_t w = 0; w < static_cast<uint32_t>(kMaxRobots); ++w) out.push_back(RobotId::from_wire(w)->name());
  return out;
}

bool is_robot_written_topic(const std::string& topic_name) {
  if (topic_name == kActuatorCommand.name || topic_name == kRobotStatus.name) return true;
  for (TeamColour t : {TeamColour::kRed, TeamColour::kBlue}) {
    if (topic_name == team_message_topic(t)) return true;
  }
  return false;
}

}  // namespace legged::dds
