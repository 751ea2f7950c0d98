// The seed's sanity checks of object recognition (section 4.2) that look at
// the blobs around a candidate, for image camera mode where the colour
// table's mistakes and the hall's clutter make blobs that are not objects.
//
// REQUIRES: the blobs of one image and the candidate's index.
// PROVIDES (pure predicates; true = the candidate passes):
//   - sits_on_green(blobs, i): the blob's bottom edge touches the image's
//     bottom, or a field_green (carpet) blob overlapping it in x has its top
//     within kOnGreenGapPx below the candidate's bottom edge or overlaps
//     the candidate's lower half. Used for goals (a goal stands on the
//     carpet) and for a ball seen near the yellow goal (seed 4.2.3: a red
//     uniform blurred against the yellow goal is orange, but not on green).
//   - goal_shape_plausible(b): the seed's "width about twice height":
//     a whole goal is about 2:1, so a blob cut by no image edge must have
//     width >= kGoalMinAspect * height (a tall thin yellow or blue patch is
//     a band, a robot or clutter, not a goal); a cut blob is not judged.
//   - more_red_than_orange(blobs, i): the seed's "more red pixels than
//     orange pixels in the orange bounding box": a red uniform whose edge
//     blurred into orange, not the ball. Blobs carry no pixel map, so the
//     robot_red pixels inside the orange box are estimated: each red blob's
//     pixel count times the share of its own box that lies in the orange
//     box, summed, and at most the orange box's pixels that are not orange.
//     A whole ball seen in front of a red robot (orange filling ~79 % of
//     its box) therefore always passes; counting every pixel of any red
//     blob touching the box (as before) hid the ball from everyone each
//     time a red robot was near it: a bias for the red team
//     (docs/behaviour.md, "Side bias").
//   - near_yellow_goal(blobs, i): a yellow blob's bounding box, grown by
//     kNearGoalPx, overlaps the orange blob's.
//   - ball_ray_meets_carpet(depression, pixel, camera height, radius,
//     reach): a ball lies on the carpet, so the ray through its centre
//     meets the plane of ball centres (radius above the carpet) no farther
//     than `reach` from the camera (the farthest a ball on the field can be
//     from a camera on it): the ray's depression below the horizontal plus
//     one pixel's angle (the centre's quantisation) must exceed
//     atan((camera height - radius) / reach). Hall clutter the colour table
//     calls orange lies at or above the horizon: no ball can be there. A
//     camera at or below the plane of ball centres passes every ray.
//   - ball_reach_m(field): that reach: the diagonal of the carpet with
//     both goals' depth, the farthest apart two points of the field are.
//   - within_side_beacons(azimuth, goal, field, beacons): the seed's "the
//     goal cannot be to the left of left side beacons nor to the right of
//     right side beacons" (4.2.2). A beacon is on a goal's left side when,
//     facing that goal from the centre spot, it stands left of the field's
//     long axis. The goal candidate's azimuth (body frame, + left) must not
//     exceed that of any left-side beacon seen in the image, nor fall below
//     that of any right-side one. Bearings come from the same image, so
//     they are at most a field of view apart and never wrap.
#pragma once

#include <vector>

#include "common/core/blob.h"
#include "common/field/field_model.h"

namespace legged::robot {

constexpr int kOnGreenGapPx = 3;
constexpr double kGoalMinAspect = 0.8;
constexpr int kNearGoalPx = 2;

bool sits_on_green(const BlobList& blobs, int index, int image_height_px);
bool goal_shape_plausible(const Blob& b, int image_width_px, int image_height_px);
bool more_red_than_orange(const BlobList& blobs, int index);
bool near_yellow_goal(const BlobList& blobs, int index);

bool ball_ray_meets_carpet(double ray_depression_rad, double pixel_rad, double camera_height_m, double radius_m,
                           double reach_m);
double ball_reach_m(const FieldModel& field);

struct SeenBeaconAzimuth {
  int beacon_index = -1;  // FieldModel::beacons()
  double azimuth_rad = 0.0;
};

bool within_side_beacons(double goal_azimuth_rad, GoalColour goal, const FieldModel& field,
                         const std::vector<SeenBeaconAzimuth>& beacons);

}  // namespace legged::robot
