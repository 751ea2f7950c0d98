#include "robot/perception/sanity_checks.h"

#include <algorithm>

namespace legged::robot {

namespace {

bool x_overlap(const Blob& a, const Blob& b) { return a.x_min_px <= b.x_max_px && b.x_min_px <= a.x_max_px; }

bool boxes_overlap(const Blob& a, const Blob& b, int grow_px) {
  return a.x_min_px - grow_px <= b.x_max_px && b.x_min_px <= a.x_max_px + grow_px &&
         a.y_min_px - grow_px <= b.y_max_px && b.y_min_px <= a.y_max_px + grow_px;
}

}  // namespace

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
  uint64_t red = 0;
  for (const Blob& r : blobs) {
    if (r.colour == ColourClass::kRobotRed && boxes_overlap(r, ball, 0)) red += r.pixel_count;
  }
  return red > ball.pixel_count;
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
