#include "tools/frames/scene_sampler.h"

#include <algorithm>
#include <cmath>

namespace legged::tools {

SampledView sample_view(const FieldModel& field, const RobotModel& model, RngStream* rng,
                        double max_angular_speed_radps) {
  SampledView view;
  const double hl = field.half_length_m(), hw = field.half_width_m();
  const double ball_r = field.def().ball_diameter_m / 2;
  view.scene.ball_m = {rng->uniform(-hl + 0.05, hl - 0.05), rng->uniform(-hw + 0.05, hw - 0.05)};
  view.viewer = static_cast<int>(rng->below(kMaxRobots));
  for (int i = 0; i < kMaxRobots; ++i) {
    worldsim::SceneRobot& r = view.scene.robots[i];
    r.id = *RobotId::from_wire(static_cast<uint32_t>(i));
    r.pose = {rng->uniform(-hl + 0.15, hl - 0.15), rng->uniform(-hw + 0.15, hw - 0.15), rng->uniform(-kPi, kPi)};
    r.on_field = i == view.viewer || rng->bernoulli(0.85);
    r.head_tilt_rad = rng->uniform(-0.6, 0.0);
    r.head_pan_rad = rng->uniform(-0.8, 0.8);
  }
  worldsim::SceneRobot& me = view.scene.robots[view.viewer];
  // Often a robot close in front, so uniforms fill a good part of some frames.
  if (rng->bernoulli(0.35)) {
    int other = static_cast<int>(rng->below(kMaxRobots - 1));
    if (other >= view.viewer) ++other;
    const double d = rng->uniform(0.25, 0.7), side = rng->uniform(-0.4, 0.4);
    const double bearing = me.pose.heading_rad + side;
    worldsim::SceneRobot& r = view.scene.robots[other];
    r.on_field = true;
    r.pose.x_m = std::clamp(me.pose.x_m + d * std::cos(bearing), -hl + 0.1, hl - 0.1);
    r.pose.y_m = std::clamp(me.pose.y_m + d * std::sin(bearing), -hw + 0.1, hw - 0.1);
  }
  const HeadDef& head = model.head;
  const double mode = rng->uniform();
  if (mode < 0.45) {
    // Tracking the ball (as TrackBall does), with some error.
    const double dx = view.scene.ball_m.x - me.pose.x_m, dy = view.scene.ball_m.y - me.pose.y_m;
    const double dist = std::max(0.05, std::hypot(dx, dy));
    double pan = std::atan2(dy, dx) - me.pose.heading_rad;
    pan = std::atan2(std::sin(pan), std::cos(pan));
    me.head_pan_rad = pan + rng->uniform(-0.15, 0.15);
    me.head_tilt_rad = std::atan2(ball_r - head.neck_height_m, dist) + rng->uniform(-0.1, 0.1);
  } else if (mode < 0.8) {
    // Scanning for beacons and goals near the horizon.
    me.head_pan_rad = rng->uniform(head.pan_min_rad, head.pan_max_rad);
    me.head_tilt_rad = rng->uniform(-0.35, head.tilt_max_rad);
  } else {
    me.head_pan_rad = rng->uniform(head.pan_min_rad, head.pan_max_rad);
    me.head_tilt_rad = rng->uniform(-1.2, head.tilt_max_rad);
  }
  me.head_pan_rad = std::clamp(me.head_pan_rad, head.pan_min_rad, head.pan_max_rad);
  me.head_tilt_rad = std::clamp(me.head_tilt_rad, head.tilt_min_rad, head.tilt_max_rad);
  view.angular_speed_radps = max_angular_speed_radps > 0.0 ? rng->uniform(0.0, max_angular_speed_radps) : 0.0;
  return view;
}

}  // namespace legged::tools
