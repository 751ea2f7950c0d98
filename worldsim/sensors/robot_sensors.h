// A robot's non-camera sensors, read from the world's exact state.
//
// REQUIRES: the World (its state after the last tick) and a wire id.
// PROVIDES: SensorReadings:
//  - ir_range_m: the head's IR range finder. A ray from the camera position
//    along the head's forward direction, projected onto the ground plane,
//    hits the nearest other active robot body or wall (border or goal box);
//    a hit within [ir.min_range_m, ir.max_range_m] reads its distance; a
//    hit closer than min_range_m reads folded back into [min, 2 min]
//    (2 min - distance: the seed's "below 10 cm, the IR will read somewhere
//    between 10-20 cm"); no hit, or one beyond max_range_m, reads
//    ir.no_target_m. As in the seed, when the effective
//    pitch tilt*cos(pan) is below ir.pitch_cutoff_rad (looking down at the
//    floor) the reading is always no_target_m.
//  - chin_switch: the ball touches the front face of the body: its surface
//    within kChinContactGapM of the front face (Box2D's 1 cm polygon skin
//    included) and its centre within the body's half width of the centre line.
//  - mouth_load (0..1): how firmly the ball sits under the head, 1 when its
//    centre is where a ball touching the front face dead-centre would be,
//    falling linearly to 0 at one ball diameter away from that spot.
//  - head and mouth joint readings: the world's actual (servo-limited) angles.
//  - leg joint readings: the angles the leg motors actually reached
//    (RobotState::leg_rad, speed-limited), not the commanded ones.
// An inactive robot reads no_target_m, no switch and no load.
#pragma once

#include <array>

#include "worldsim/physics/world.h"

namespace legged::worldsim {

constexpr double kChinContactGapM = 0.015;

struct SensorReadings {
  double ir_range_m = 0.0;
  bool chin_switch = false;
  double mouth_load = 0.0;
  double head_tilt_rad = 0.0;
  double head_pan_rad = 0.0;
  double mouth_rad = 0.0;
  std::array<double, 12> leg_rad{};  // FL, FR, RL, RR x (A1, A2, A3)
};

SensorReadings read_sensors(const World& world, int wire_id);

}  // namespace legged::worldsim
