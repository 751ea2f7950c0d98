// Conversions between the world core's types and the IDL samples. Every
// incoming sample is checked: a command with a non-finite or absurd value
// is refused (the robot then stands still for the tick) with a reason.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "actuator.h"
#include "common/config/robot_model.h"
#include "common/core/blob.h"
#include "sensor.h"
#include "world.h"
#include "worldsim/journal/tick_inputs.h"
#include "worldsim/physics/world.h"
#include "worldsim/sensors/robot_sensors.h"

namespace legged::worldsim {

// The body command carried by an ActuatorCommand: its leg frames (what a
// world with legs on moves the body by), the walk request as velocities
// (read only with legs off), head and mouth; or the reason it is refused.
// The conversion itself is worldsim/journal/tick_inputs.h's, on the
// command's WireCommand (the values the world journals).
std::optional<RobotCommand> to_robot_command(const legged::msg::ActuatorCommand& cmd, std::string* why_refused);

// Every value of an ActuatorCommand that to_robot_command() reads.
WireCommand wire_command_of(const legged::msg::ActuatorCommand& cmd);

// A WorldControl as the plain ControlInput the world applies and journals.
ControlInput control_input_of(const legged::msg::WorldControl& control);

void fill_sensor_frame(const World& world, int wire_id, uint32_t game_revision, const BlobList& blobs, const SensorReadings& sensors,
                       legged::msg::SensorFrame* out);

// Image camera mode: replaces the frame's camera part (filled by
// fill_sensor_frame) with a width x height YUV image (Y, U, V bytes per
// pixel, row-major) and no blobs.
void set_camera_image(int width_px, int height_px, const std::vector<uint8_t>& yuv, legged::msg::SensorFrame* out);

// `game_revision`: the GameState revision in force for the world's tick
// (the last TICK_DONE applied), which its SensorFrames carry too.
void fill_world_truth(const World& world, const std::array<bool, kMaxRobots>& answered,
                      uint32_t controls_applied, uint32_t game_revision, legged::msg::WorldTruth* out);

}  // namespace legged::worldsim
