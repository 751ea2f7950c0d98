// Object recognition from colour blobs (seed section 4.2): beacons first,
// then goals, then the ball, whose sanity checks use the landmarks, and
// last the robots.
//
// REQUIRES: the blobs of one camera image (common/core/blob.h; centroids in
//           continuous image coordinates, the mean of pixel centres), the
//           head tilt, pan and roll readings and the IR range at which the
//           image was taken, the robot model (camera, head geometry, body,
//           IR) and the field model (object sizes, beacon colours). Every
//           measurement goes through the camera-to-neck 3D transform of the
//           three head angles (CameraView) before the sanity checks.
// PROVIDES: Percepts (robot/perception/percepts.h), neck-relative, in the
//           body frame:
//   - beacons: each pink blob paired with the closest unused yellow, blue or
//     green blob directly above or below it (similar widths, centroids
//     close); which colour is on top names the FieldModel beacon. Distance
//     from the apparent height of the two bands (one band when the other is
//     cut by the image edge); confidence BeaconCF = 1000*mass/(2*d^2), mass
//     the pixels of both blobs and d the apparent band side in pixels (the
//     larger of the pair's mean width and mean band height), capped at 1000.
//   - goals: the largest remaining yellow and blue blob that is shaped like
//     a goal and sits on the carpet (sanity_checks.h); when both are seen
//     only the bigger is kept. Distance from the ground intersection of the
//     ray through the blob's bottom edge, or, when the bottom is cut by the
//     image edge, from the top edge against goal_height_m. A goal is also
//     refused when its centre's bearing lies outside the side beacons seen
//     in the same image (left of a beacon on the goal's left side of the
//     field, or right of one on its right: sanity_checks.h). GoalCF =
//     1000*mass/(w*h) with the seed's guess for an obstructed goal (extend
//     the height to w/2 or the width to 2h), capped at 1000.
//   - ball: the orange blobs in decreasing bounding-box size; the first whose
//     centre lies below 20 degrees of elevation from the neck and lower in the
//     image geometry (ray elevation) than every beacon and goal seen, whose
//     centre ray meets the carpet's ball plane within the field's reach
//     (ball_ray_meets_carpet: not at or above the horizon), that
//     is not mostly red (more robot_red than orange pixels around it: a
//     blurred red uniform) and, when it touches a yellow blob, sits on the
//     carpet (sanity_checks.h). Distance
//     fuses two estimates weighted by their pixel-quantisation variance: the
//     angular size of the larger uncut extent against ball_diameter_m, and
//     the ray through the blob centre meeting the plane of the ball centre
//     (with a cut blob: the tangent ray through its uncut top or bottom
//     edge). BallCF = 1000*mass/(pi*w/2*h/2), capped at 1000.
//   - robots: recognise_robot (robot/perception/robots/recognise_robots.h,
//     the seed's RRA with IR fusion) for red, then blue, measuring distance
//     with `robot_distance` (the curve the robot loaded,
//     robot/perception/robots/robot_distance_file.h).
// Pure; never fails: objects that cannot be measured are left unseen.
#pragma once

#include "common/config/robot_model.h"
#include "common/core/blob.h"
#include "common/field/field_model.h"
#include "robot/core/sensor_inputs.h"
#include "robot/perception/percepts.h"
#include "robot/perception/robots/robot_distance.h"

namespace legged::robot {

// The ball's elevation limit from the neck (seed 4.2.3).
constexpr double kMaxBallElevationRad = 20.0 * kPi / 180.0;

Percepts perceive(const BlobList& blobs, const JointAngles& head, double ir_range_m, const RobotModel& model,
                  const FieldModel& field, const RobotDistanceFit& robot_distance);

// The same without an IR reading (the IR reads no target).
Percepts perceive(const BlobList& blobs, const JointAngles& head, const RobotModel& model,
                  const FieldModel& field, const RobotDistanceFit& robot_distance);

}  // namespace legged::robot
