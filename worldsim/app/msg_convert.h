// Conversions between the world core's types and the IDL samples. Every
// incoming sample is checked: a command with a non-finite or absurd value
// is refused (the robot then stands still for the tick) with a reason.
#pragma once

#include <optional>
#include <string>

#include "actuator.h"
#include "common/config/robot_model.h"
#include "common/core/blob.h"
#include "sensor.h"
#include "world.h"
#include "worldsim/physics/world.h"
#include "worldsim/sensors/robot_sensors.h"

namespace legged::worldsim {

// The body command carried by an ActuatorCommand (the foundation world
// follows the walk request directly), or the reason it is refused.
std::optional<RobotCommand> to_robot_command(const legged::msg::ActuatorCommand& cmd, std::string* why_refused);

void fill_sensor_frame(const World& world, int wire_id, uint32_t game_revision, const BlobList& blobs, const SensorReadings& sensors,
                       legged::msg::SensorFrame* out);

void fill_world_truth(const World& world, const std::array<bool, kMaxRobots>& answered,
                      uint32_t controls_applied, legged::msg::WorldTruth* out);

}  // namespace legged::worldsim
