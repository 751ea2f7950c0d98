#include "worldsim/camera/scene_geometry.h"

#include <algorithm>
#include <cmath>

#include "worldsim/physics/field_bodies.h"

namespace legged::worldsim {

namespace {

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

Vec3 at(const Vec2& p, double z) { return {p.x, p.y, z}; }

// A vertical rectangle over the ground segment a-b from z0 to z1.
Face vertical_face(const Vec2& a, const Vec2& b, double z0, double z1, ColourClass colour, uint8_t object) {
  return make_face({at(a, z0), at(b, z0), at(b, z1), at(a, z1)}, colour, object);
}

// A face that is only drawn: corners, colour and object; no centre or normal.
Face drawn_face(const std::array<Vec3, 4>& corners, ColourClass colour, uint8_t object) {
  Face f;
  f.corners_m = corners;
  f.colour = colour;
  f.object = object;
  return f;
}

Face drawn_vertical_face(const Vec2& a, const Vec2& b, double z0, double z1, ColourClass colour, uint8_t object) {
  return drawn_face({at(a, z0), at(b, z0), at(b, z1), at(a, z1)}, colour, object);
}

}  // namespace

Face make_face(const std::array<Vec3, 4>& corners, ColourClass colour, uint8_t object) {
  Face f;
  f.corners_m = corners;
  f.colour = colour;
  f.object = object;
  f.centre_m = (corners[0] + corners[1] + corners[2] + corners[3]) * 0.25;
  Vec3 n = cross(corners[1] - corners[0], corners[3] - corners[0]);
  const double len = n.norm();
  f.normal = len > 0 ? n * (1.0 / len) : Vec3{0, 0, 1};
  return f;
}

StaticScene build_static_scene(const FieldModel& field) {
  StaticScene s;
  for (const Vec2& p : field.border_m()) s.carpet_m.push_back(at(p, 0.0));
  const FieldDef& d = field.def();
  for (const WallSegment& w : field_wall_segments(field)) {
    if (w.kind == WallKind::kBorder) {
      s.border_walls.push_back(
          vertical_face(w.a_m, w.b_m, 0.0, d.wall_height_m, ColourClass::kWhite, object_id::kBorder));
      continue;
    }
    const bool yellow = w.goal == GoalColour::kYellow;
    s.goal_faces.push_back(vertical_face(w.a_m, w.b_m, 0.0, d.goal_height_m,
                                         yellow ? ColourClass::kYellow : ColourClass::kBlue,
                                         yellow ? object_id::kYellowGoal : object_id::kBlueGoal));
  }
  const double hx = field.half_length_m(), gw = d.goal_width_m / 2, depth = d.goal_depth_m;
  for (double sx : {1.0, -1.0}) {
    const double x0 = sx * hx, x1 = sx * (hx + depth);
    s.goal_floors.push_back(make_face({Vec3{x0, -gw, 0}, Vec3{x1, -gw, 0}, Vec3{x1, gw, 0}, Vec3{x0, gw, 0}},
                                      ColourClass::kFieldGreen, object_id::kCarpet));
  }
  return s;
}

std::array<Face, 3> beacon_faces(const FieldModel& field, int index, const Vec3& camera_m) {
  const Beacon& b = field.beacons()[static_cast<size_t>(index)];
  const FieldDef& d = field.def();
  Vec2 to_beacon = b.position_m - Vec2{camera_m.x, camera_m.y};
  const double len = to_beacon.norm();
  to_beacon = len > 1e-9 ? to_beacon * (1.0 / len) : Vec2{1.0, 0.0};
  const Vec2 across = Vec2{-to_beacon.y, to_beacon.x} * (d.beacon_diameter_m / 2);
  const Vec2 l = b.position_m + across, r = b.position_m - across;
  const uint8_t obj = static_cast<uint8_t>(object_id::kFirstBeacon + index);
  const double z1 = d.beacon_base_m, z2 = z1 + d.beacon_band_m, z3 = z2 + d.beacon_band_m;
  return {vertical_face(l, r, 0.0, z1, ColourClass::kWhite, obj), drawn_vertical_face(l, r, z1, z2, b.bottom, obj),
          drawn_vertical_face(l, r, z2, z3, b.top, obj)};
}

int robot_faces(const BodyDef& body, RobotId id, const Pose2D& pose, const Vec3& camera_m, std::vector<Face>* out) {
  const double hl = body.length_m / 2, hw = body.width_m / 2;
  const std::array<Vec2, 4> c = {pose.to_parent({hl, -hw}), pose.to_parent({hl, hw}), pose.to_parent({-hl, hw}),
                                 pose.to_parent({-hl, -hw})};
  const Vec2 centre = pose.position();
  const Vec2 cam{camera_m.x, camera_m.y};
  const double z_band = body.uniform_height_m, z_top = body.uniform_height_m + body.uniform_size_m;
  const ColourClass team = id.team == TeamColour::kRed ? ColourClass::kRobotRed : ColourClass::kRobotBlue;
  const uint8_t obj = static_cast<uint8_t>(object_id::kFirstRobot + id.wire());
  int added = 0;
  for (int k = 0; k < 4; ++k) {
    const Vec2& a = c[k];
    const Vec2& b = c[(k + 1) % 4];
    const Vec2 mid = (a + b) * 0.5;
    const Vec2 outward = mid - centre;
    if (outward.dot(cam - mid) <= 0.0) continue;  // back face of a convex box
    out->push_back(drawn_vertical_face(a, b, 0.0, z_band, ColourClass::kUnclassified, obj));
    out->push_back(drawn_vertical_face(a, b, z_band, z_top, team, obj));
    added += 2;
  }
  if (camera_m.z > z_top) {
    out->push_back(drawn_face({at(c[0], z_top), at(c[1], z_top), at(c[2], z_top), at(c[3], z_top)},
                              ColourClass::kUnclassified, obj));
    ++added;
  }
  return added;
}

double robot_depth_m(const BodyDef& body, const Pose2D& pose, const Vec3& camera_m) {
  const Vec2 rel = pose.to_relative({camera_m.x, camera_m.y});
  const double hl = body.length_m / 2, hw = body.width_m / 2;
  const double dx = std::max(0.0, std::abs(rel.x) - hl), dy = std::max(0.0, std::abs(rel.y) - hw);
  return std::hypot(dx, dy);
}

}  // namespace legged::worldsim
