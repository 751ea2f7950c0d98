// The identities of DDS-Security (docs/security.md): one per role of a
// match. Each identity is a certificate whose subject is
// "CN=<name>,O=legged-league" and a permissions grant for that subject.
//
// - name() is the file-system and certificate name: "world", "referee",
//   "robot-red-1" .. "robot-blue-3", "operator", "tournament", "monitor",
//   "scenario".
// - A robot's identity carries its RobotId; the others carry none.
// - The topics robots write (ActuatorCommand, RobotStatus, TeamMessage) are
//   split by partition, one per robot ("red-1"): access control lets each
//   robot write only in its own, and a reader drops a sample whose robot_id
//   is not its writer's partition (DdsContext), so no robot speaks for
//   another.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/core/robot_id.h"
#include "common/core/status.h"

namespace legged::dds {

enum class SecurityRole { kWorld, kReferee, kRobot, kOperator, kTournament, kMonitor, kScenario };

struct SecurityIdentity {
  SecurityRole role = SecurityRole::kMonitor;
  std::optional<RobotId> robot;  // set for kRobot only

  static SecurityIdentity world() { return {SecurityRole::kWorld, std::nullopt}; }
  static SecurityIdentity referee() { return {SecurityRole::kReferee, std::nullopt}; }
  static SecurityIdentity of_robot(RobotId id) { return {SecurityRole::kRobot, id}; }
  static SecurityIdentity operator_() { return {SecurityRole::kOperator, std::nullopt}; }
  static SecurityIdentity tournament() { return {SecurityRole::kTournament, std::nullopt}; }
  static SecurityIdentity monitor() { return {SecurityRole::kMonitor, std::nullopt}; }
  // `legged scenario`'s launcher: gives the referee commands and gates, and
  // reads what a scenario checks (the world's truth and orders, beliefs).
  static SecurityIdentity scenario() { return {SecurityRole::kScenario, std::nullopt}; }

  std::string name() const;
  // The certificate subject in RFC 2253 order, as the permissions grant names it.
  std::string subject_rfc2253() const { return "CN=" + name() + ",O=" + kOrganisation; }
  static constexpr const char* kOrganisation = "legged-league";
};

// Every identity `legged keys init` creates, in a fixed order.
std::vector<SecurityIdentity> all_identities();

// "world", "robot-blue-2", ...; an error naming the known ones otherwise.
Expected<SecurityIdentity> parse_identity(const std::string& name);

// The partition a robot's writers use ("red-1"), and the partitions a
// reader of a robot-written topic listens on (all six).
std::string robot_partition(RobotId id);
std::vector<std::string> all_robot_partitions();

// True for the topics robots write (ActuatorCommand, RobotStatus and the
// team topics), which are split by robot partition under DDS-Security.
bool is_robot_written_topic(const std::string& topic_name);

}  // namespace legged::dds
