#include "worldsim/physics/field_bodies.h"

#include <box2d/box2d.h>

#include <cmath>

namespace legged::worldsim {

namespace {

constexpr double kEps = 1e-9;

// The mouth is the border edge lying on a goal line between the posts.
bool is_goal_mouth(const Vec2& a, const Vec2& b, const FieldModel& field) {
  const double hx = field.half_length_m(), gw = field.def().goal_width_m / 2;
  const bool on_line = std::abs(std::abs(a.x) - hx) < kEps && std::abs(std::abs(b.x) - hx) < kEps;
  return on_line && std::abs(a.y) <= gw + kEps && std::abs(b.y) <= gw + kEps;
}

b2Vec2 to_b2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x), static_cast<float>(v.y)); }

}  // namespace

std::vector<WallSegment> field_wall_segments(const FieldModel& field) {
  std::vector<WallSegment> out;
  const auto& border = field.border_m();
  for (size_t i = 0; i < border.size(); ++i) {
    const Vec2& a = border[i];
    const Vec2& b = border[(i + 1) % border.size()];
    if (is_goal_mouth(a, b, field)) continue;
    out.push_back({a, b, WallKind::kBorder, GoalColour::kYellow});
  }
  const double hx = field.half_length_m(), gw = field.def().goal_width_m / 2;
  const double d = field.def().goal_depth_m;
  for (GoalColour g : {GoalColour::kYellow, GoalColour::kBlue}) {
    const double s = g == GoalColour::kYellow ? 1.0 : -1.0;
    const Vec2 line_left{s * hx, gw}, line_right{s * hx, -gw};
    const Vec2 back_left{s * (hx + d), gw}, back_right{s * (hx + d), -gw};
    out.push_back({back_left, back_right, WallKind::kGoalBack, g});
    out.push_back({line_left, back_left, WallKind::kGoalSide, g});
    out.push_back({line_right, back_right, WallKind::kGoalSide, g});
  }
  return out;
}

void add_field_bodies(b2World* world, const FieldModel& field, const StaticFieldMaterial& material) {
  b2BodyDef body_def;
  body_def.type = b2_staticBody;
  b2Body* walls = world->CreateBody(&body_def);
  for (const WallSegment& w : field_wall_segments(field)) {
    b2EdgeShape edge;
    edge.SetTwoSided(to_b2(w.a_m), to_b2(w.b_m));
    b2FixtureDef fd;
    fd.shape = &edge;
    fd.friction = material.wall_friction;
    fd.restitution = material.wall_restitution;
    fd.userData.pointer =
        static_cast<uintptr_t>(w.kind == WallKind::kBorder ? FixtureTag::kWall : FixtureTag::kGoalWall);
    walls->CreateFixture(&fd);
  }
  for (const Beacon& beacon : field.beacons()) {
    b2CircleShape circle;
    circle.m_p = to_b2(beacon.position_m);
    circle.m_radius = static_cast<float>(field.def().beacon_diameter_m / 2);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.friction = material.wall_friction;
    fd.restitution = material.wall_restitution;
    fd.userData.pointer = static_cast<uintptr_t>(FixtureTag::kBeacon);
    walls->CreateFixture(&fd);
  }
}

}  // namespace legged::worldsim
