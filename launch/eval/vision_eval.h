// The vision evaluation behind `legged vision-eval`: the robot's
// whole onboard vision (colour table, blob formation, recognition) on
// held-out images the world renders, scored against the renderer's ground
// truth.
//
// REQUIRES: the field and robot model, a colour table, VisionEvalParams
//           (seed, frames per lighting level, the lighting levels, noise).
// PROVIDES: per lighting level:
//   - pixel accuracy: per ground-truth class, the share of its pixels the
//     table classifies as that class (recall), and over all pixels;
//   - ball: a frame is positive when at least kMinBallPixels of the ball
//     are visible and its centre is within kBallRangeM of the neck
//     (ground distance); a detection is correct when its ground position is
//     within max(0.15 m, 25 % of the true distance) of the truth. Recall =
//     positive frames with a correct detection / positive frames; precision
//     = correct detections / all detections in frames with some of the ball
//     in view or none; false balls = frames with none of the ball in view
//     (so only the hall's skin and orange-ish clutter, the robots' red and
//     the goals are there to fool it) that report a ball, per such frame;
//   - distances: the median of |measured - true| / true for the ball
//     (correct detections), the beacons (each recognised beacon against
//     its true axis; one named for a beacon not in view is counted as
//     misidentified instead) and the goals (the goal mouth centre; the
//     percept's reference point, the goal's nearest visible bottom edge,
//     is near it). For the beacons also the median signed error (its sign
//     tells a bias long or short).
//   - beacon frames: a frame shows a beacon when each of its two coloured
//     bands has at least kMinBeaconBandPixels pixels in view; of the frames
//     that show one, the share in which a beacon shown is recognised as
//     itself;
//   - robots (seed 4.3, per team colour): a frame is positive for a team
//     when a robot of that team shows at least kMinRobotPixels of its
//     uniform and stands within kRobotRangeM of the viewer's camera
//     (horizontal distance to its nearest body point: what the RRA
//     measures; inside the seed's 0.6 m cut so that distance noise does
//     not decide). A reported robot is correct when its ground point is
//     within max(0.10 m, 35 % of that robot's distance) of the body of a
//     robot of its team with some uniform in view. Recall = positive
//     frame-teams with a correct report / positive ones; precision =
//     correct reports / reports; median relative error of the correct
//     reports' camera_distance_m against the true camera distance. The
//     views carry no IR reading (the RRA's visual path alone).
// Frames are those of tools/frames/render_set.h's sampler (random robots,
// ball and head directions), view i of seed S depending only on (S, i); the
// lighting level only changes the light; hall_seed and light_warmth are
// the image camera's (worldsim/camera/image_camera.h): the hall behind the
// walls and the light's colour. Deterministic.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "common/config/robot_model.h"
#include "common/core/colour_class.h"
#include "common/field/field_model.h"
#include "robot/perception/robots/robot_distance.h"
#include "robot/vision/colour_table.h"

namespace legged::eval {

constexpr int kMinBallPixels = 4;
constexpr double kBallRangeM = 1.5;
constexpr int kMinRobotPixels = 20;
constexpr int kMinBeaconBandPixels = 6;
constexpr double kRobotRangeM = 0.5;

struct VisionEvalParams {
  uint64_t seed = 77;            // held out: the default table is trained on seed 2000
  int frames_per_level = 200;
  std::vector<double> lighting = {1.0, 0.7, 0.4};
  double noise_sigma = 2.0;
  uint64_t hall_seed = 2000;  // the hall the default table was trained in
  double light_warmth = 0.0;  // the training light's colour
};

struct LevelResult {
  double lighting = 1.0;
  int frames = 0;
  std::array<int64_t, kColourClassCount> class_pixels{};
  std::array<int64_t, kColourClassCount> class_correct{};
  int64_t pixels = 0, pixels_correct = 0;
  // [true class][classified as]: every scored pixel.
  std::array<std::array<int64_t, kColourClassCount>, kColourClassCount> confusion{};

  int ball_positive_frames = 0, ball_recalled = 0;  // recall
  int ball_detections = 0, ball_correct = 0;        // precision
  int no_ball_frames = 0, false_ball_frames = 0;    // false balls per frame

  std::vector<double> ball_rel_errors, beacon_rel_errors, goal_rel_errors;
  std::vector<double> beacon_signed_rel_errors;  // (measured - true) / true: + = long
  int beacons_recognised = 0, beacons_misidentified = 0;
  int beacon_frames = 0, beacon_frames_identified = 0;  // frames that show a beacon
  int goals_recognised = 0, goals_wrong_colour = 0;

  int robot_positive = 0, robot_recalled = 0;  // frame-teams
  int robot_reports = 0, robot_correct = 0;
  std::vector<double> robot_rel_errors;

  double pixel_accuracy() const { return pixels ? static_cast<double>(pixels_correct) / pixels : 0.0; }
  // -1 when the class has no pixels at this level.
  double class_accuracy(ColourClass c) const;
  double ball_recall() const { return ball_positive_frames ? double(ball_recalled) / ball_positive_frames : 0.0; }
  double ball_precision() const { return ball_detections ? double(ball_correct) / ball_detections : 1.0; }
  double false_balls_per_frame() const { return no_ball_frames ? double(false_ball_frames) / no_ball_frames : 0.0; }
  double beacon_frame_recall() const { return beacon_frames ? double(beacon_frames_identified) / beacon_frames : 0.0; }
  double robot_recall() const { return robot_positive ? double(robot_recalled) / robot_positive : 0.0; }
  double robot_precision() const { return robot_reports ? double(robot_correct) / robot_reports : 1.0; }
};


// progress(level_index, frames_done) is called every 50 frames; may be empty.
// robot_distance: the curve recognition measures robots with (the loaded one,
// robot/perception/robots/robot_distance_file.h).
std::vector<LevelResult> run_vision_eval(const FieldModel& field, const RobotModel& model,
                                         std::shared_ptr<const robot::vision::ColourTable> table,
                                         const robot::RobotDistanceFit& robot_distance,
                                         const VisionEvalParams& params,
                                         void (*progress)(int level, int frames_done) = nullptr);

}  // namespace legged::eval
