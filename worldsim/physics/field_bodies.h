// The static field as straight wall segments, and its Box2D bodies.
//
// REQUIRES: a FieldModel.
// PROVIDES: field_wall_segments(): the border walls (the angled-corner
//           polygon without the two goal mouths) and each goal box's back and
//           side walls, as pure geometry shared by physics, camera and IR;
//           add_field_bodies(): the same walls as static two-sided Box2D
//           edges plus the beacons as static circles, with fixture tags so
//           the contact listener can pick restitution per pair.
#pragma once

#include <cstdint>
#include <vector>

#include "common/core/geometry.h"
#include "common/field/field_model.h"

class b2World;

namespace legged::worldsim {

enum class WallKind { kBorder, kGoalBack, kGoalSide };

struct WallSegment {
  Vec2 a_m;
  Vec2 b_m;
  WallKind kind = WallKind::kBorder;
  GoalColour goal = GoalColour::kYellow;  // meaningful for goal walls only
};

// Deterministic order: border segments counter-clockwise as in border_m(),
// then the yellow goal's walls, then the blue goal's.
std::vector<WallSegment> field_wall_segments(const FieldModel& field);

// Fixture tags (b2FixtureUserData::pointer).
enum class FixtureTag : uintptr_t { kNone = 0, kWall, kGoalWall, kBeacon, kBall, kRobot };

struct StaticFieldMaterial {
  float wall_friction = 0.2f;
  float wall_restitution = 0.6f;
};

void add_field_bodies(b2World* world, const FieldModel& field, const StaticFieldMaterial& material);

}  // namespace legged::worldsim
