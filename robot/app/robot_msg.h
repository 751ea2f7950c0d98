// Conversions between the robot core's types and the IDL samples. Incoming
// samples are checked; a malformed one is refused with a reason.
#pragma once

#include <string>

#include "actuator.h"
#include "robot/core/robot_brain.h"
#include "sensor.h"
#include "status.h"

namespace legged::robot {

// The largest camera image a SensorFrame carries (idl/sensor.idl).
constexpr int kMaxImageWidthPx = 176;
constexpr int kMaxImageHeightPx = 120;

// Fills `in` (blobs or image, joints, switches) from the frame; false with a
// reason when the frame is malformed (unknown colour or camera mode, NaN
// joint, bad bounds, an image whose bytes do not fill its size).
bool from_sensor_frame(const legged::msg::SensorFrame& frame, RobotInputs* in, std::string* why);

void to_actuator_command(RobotId id, int64_t tick, const RobotOutputs& out, legged::msg::ActuatorCommand* cmd);

void to_robot_status(RobotId id, int64_t tick, const RobotOutputs& out, uint32_t cycle_ns,
                     legged::msg::RobotStatus* status);

}  // namespace legged::robot
