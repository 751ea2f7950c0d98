// Conversions between the robot core's types and the IDL samples. Incoming
// samples are checked; a malformed one is refused with a reason.
#pragma once

#include <string>

#include "actuator.h"
#include "robot/core/robot_brain.h"
#include "sensor.h"
#include "status.h"

namespace legged::robot {

// Fills `in` (blobs, joints, switches) from the frame; false with a reason
// when the frame is malformed (unknown colour, NaN joint, bad bounds).
bool from_sensor_frame(const legged::msg::SensorFrame& frame, RobotInputs* in, std::string* why);

void to_actuator_command(RobotId id, int64_t tick, const RobotOutputs& out, legged::msg::ActuatorCommand* cmd);

void to_robot_status(RobotId id, int64_t tick, const RobotOutputs& out, uint32_t cycle_ns,
                     legged::msg::RobotStatus* status);

}  // namespace legged::robot
