#include "robot/perception/sanity_checks.h"

#include <algorithm>
#include <cmath>

namespace legged::robot {

namespace {

bool x_overlap(const Blob& a, const Blob& b) { return a.x_min_px <= b.x_max_px && b.x_min_px <= a.x_max_px; }

bool boxes_overlap(const Blob& a, const Blob& b, int grow_px) {
  return a.x_min_px - grow_px <= b.x_max_px && b.x_min_px <= a.x_max_px + grow_px &&
         a.y_min_px - grow_px <= b.y_max_px && b.y_min_px <= a.y_max_px + grow_px;
}

// Pixels of the intersection of two blobs' bounding boxes (0 if apart).
double box_intersection_px(const Blob& a, const Blob& b) {
  const int w = std::min(a.x_max_px, b.x_max_px) - std::max(a.x_min_px, b.x_min_px) + 1;
  const int h = std::min(a.y_max_px, b.y_max_px) - std::max(a.y_min_px, b.y_min_px) + 1;
  return w > 0 && h > 0 ? static_cast<double>(w) * h : 0.0;
}

}  // namespace

bool ball_ray_meets_carpet(double ray_depression_rad, double pixel_rad, double camera_height_m, double radius_m,
                           double reach_m) {
  const double drop_m = camera_height_m - radius_m;
  if (!(drop_m > 0.0)) return true;
  return ray_depression_rad + pixel_rad > std::atan2(drop_m, reach_m);
}

double ball_reach_m(const FieldModel& field) {
  const FieldDef& d = field.def();
  return std::hypot(d.length_m + 2.0 * d.goal_depth_m, d.width_m);
}

bool sits_on_green(const BlobList& blobs, int index, int image_height_px) {
  const Blob& c = blobs[index];
  if (c.y_max_px >= image_height_px - 1) return true;
  const int lower_half_px = (c.y_min_px + c.y_max_px + 1) / 2;
  for (const Blob& g : blobs) {
    if (g.colour != ColourClass::kFieldGreen || !x_overlap(g, c)) continue;
    const bool just_below = g.y_min_px > c.y_max_px && g.y_min_px - c.y_max_px <= kOnGreenGapPx;
    const bool around_bottom = g.y_min_px <= c.y_max_px && g.y_max_px >= lower_half_px;
    if (just_below || around_bottom) return true;
  }
  return false;
}

bool goal_shape_plausible(const Blob& b, int image_width_px, int image_height_px) {
  const bool cut = b.x_min_px <= 0 || b.y_min_px <= 0 || b.x_max_px >= image_width_px - 1 ||
                   b.y_max_px >= image_height_px - 1;
  if (cut) return true;
  return b.width_px() >= kGoalMinAspect * b.height_px();
}

bool more_red_than_orange(const BlobList& blobs, int index) {
  const Blob& ball = blobs[index];
  const double box_px = static_cast<double>(ball.width_px()) * ball.height_px();
  double red_in_box_px = 0.0;
  for (const Blob& r : blobs) {
    if (r.colour != ColourClass::kRobotRed) continue;
    const double overlap_px = box_intersection_px(r, ball);
    if (overlap_px <= 0.0) continue;
    // A blob's pixels spread evenly over its box.
    red_in_box_px += r.pixel_count * overlap_px / (static_cast<double>(r.width_px()) * r.height_px());
  }
  // A pixel has one class: what the orange pixels cover is not red.
  red_in_box_px = std::min(red_in_box_px, box_px - ball.pixel_count);
  return red_in_box_px > ball.pixel_count;
}

bool near_yellow_goal(const BlobList& blobs, int index) {
  const Blob& ball = blobs[index];
  return std::any_of(blobs.begin(), blobs.end(), [&](const Blob& y) {
    return y.colour == ColourClass::kYellow && boxes_overlap(y, ball, kNearGoalPx);
  });
}

bool within_side_beacons(double goal_azimuth_rad, GoalColour goal, const FieldModel& field,
                         const std::vector<SeenBeaconAzimuth>& beacons) {
  const Vec2 facing = field.goal_centre_m(goal);
  const Vec2 left_of_facing{-facing.y, facing.x};
  for (const SeenBeaconAzimuth& b : beacons) {
    if (b.beacon_index < 0 || b.beacon_index >= static_cast<int>(field.beacons().size())) continue;
    const double side = field.beacons()[b.beacon_index].position_m.dot(left_of_facing);
    if (side > 0.0 && goal_azimuth_rad > b.azimuth_rad) return false;
    if (side < 0.0 && goal_azimuth_rad < b.azimuth_rad) return false;
  }
  return true;
}

}  // namespace legged::robot
