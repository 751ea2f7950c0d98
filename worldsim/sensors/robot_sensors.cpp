#include "worldsim/sensors/robot_sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/core/camera_geometry.h"
#include "worldsim/physics/field_bodies.h"

namespace legged::worldsim {

namespace {

constexpr double kNoHit = std::numeric_limits<double>::infinity();

// Distance along the unit ray origin + t*dir to segment a-b, or kNoHit.
double ray_segment(const Vec2& origin, const Vec2& dir, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double denom = dir.cross(e);
  if (std::abs(denom) < 1e-12) return kNoHit;
  const Vec2 w = a - origin;
  const double t = w.cross(e) / denom;
  const double s = w.cross(dir) / denom;
  if (t < 0.0 || s < 0.0 || s > 1.0) return kNoHit;
  return t;
}

// Seed 4.3.1: "Below 10 cm, the IR will read somewhere between 10-20 cm". A
// triangulating range finder's output peaks at its minimum range and falls
// again closer in, so a target at d < min reads as far beyond min as it is
// short of it (folded back), within [min, 2 min]. Ours: the seed gives the
// band, not the curve.
double near_fold_reading_m(double distance_m, const IrDef& ir) {
  if (distance_m >= ir.min_range_m) return distance_m;
  return 2.0 * ir.min_range_m - std::max(distance_m, 0.0);
}

double ir_range(const World& world, int wire_id) {
  const WorldDef& def = world.def();
  const IrDef& ir = def.robot.ir;
  const RobotState& me = world.robot(wire_id);
  if (me.head_tilt_rad * std::cos(me.head_pan_rad) < ir.pitch_cutoff_rad) return ir.no_target_m;
  const HeadCameraPose head = head_camera_pose(def.robot.head, me.head_tilt_rad, me.head_pan_rad);
  const Vec2 origin = me.pose.to_parent({head.position_m.x, head.position_m.y});
  const Vec2 dir = Vec2::from_polar(1.0, me.pose.heading_rad + me.head_pan_rad);
  double nearest = kNoHit;
  for (const WallSegment& w : field_wall_segments(def.field)) {
    nearest = std::min(nearest, ray_segment(origin, dir, w.a_m, w.b_m));
  }
  const double hl = def.robot.body.length_m / 2, hw = def.robot.body.width_m / 2;
  for (int i = 0; i < kMaxRobots; ++i) {
    const RobotState& r = world.robot(i);
    if (i == wire_id || !r.active) continue;
    const std::array<Vec2, 4> c = {r.pose.to_parent({hl, -hw}), r.pose.to_parent({hl, hw}), r.pose.to_parent({-hl, hw}),
                                   r.pose.to_parent({-hl, -hw})};
    for (int k = 0; k < 4; ++k) nearest = std::min(nearest, ray_segment(origin, dir, c[k], c[(k + 1) % 4]));
  }
  if (nearest > ir.max_range_m) return ir.no_target_m;
  return near_fold_reading_m(nearest, ir);
}

}  // namespace

SensorReadings read_sensors(const World& world, int wire_id) {
  const WorldDef& def = world.def();
  const RobotState& me = world.robot(wire_id);
  SensorReadings s;
  s.head_tilt_rad = me.head_tilt_rad;
  s.head_pan_rad = me.head_pan_rad;
  s.mouth_rad = me.mouth_rad;
  s.leg_rad = me.leg_rad;
  if (!me.active) {
    s.ir_range_m = def.robot.ir.no_target_m;
    return s;
  }
  s.ir_range_m = ir_range(world, wire_id);

  const double r = def.field.def().ball_diameter_m / 2;
  const double front = def.robot.body.length_m / 2;
  const Vec2 ball = me.pose.to_relative(world.ball().position_m);
  const double gap = ball.x - r - front;
  s.chin_switch = gap > -r && gap <= kChinContactGapM && std::abs(ball.y) <= def.robot.body.width_m / 2;
  // The spot a dead-centre touching ball occupies (skin of 1 cm included).
  const Vec2 held{front + 0.01 + r, 0.0};
  s.mouth_load = std::clamp(1.0 - (ball - held).norm() / (2 * r), 0.0, 1.0);
  return s;
}

}  // namespace legged::worldsim
