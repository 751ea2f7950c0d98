// One robot's whole onboard cycle, as a pure function of its inputs and its
// seeded state (DESIGN section 3):
//
//   [vision (image -> blobs)] -> perception (blobs -> percepts) -> world model
//   -> behaviour -> motion
//
// REQUIRES: RobotInputs for tick t: the robot's own sensors (camera image or
//           blobs, joint readings, IR, switches) and the GameState(t). Never
//           truth.
// PROVIDES: RobotOutputs for tick t: 5 effector frames of joint targets,
//           the walk request, PWalk's odometry for the tick, and the belief
//           (pose, ball) for RobotStatus.
//
// No DDS, no wall clock, no global state: robot/app adapts samples to these
// types. The same inputs in the same order give the same outputs.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/config/robot_model.h"
#include "common/config/team_config.h"
#include "common/core/blob.h"
#include "common/core/game_state.h"
#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "common/field/field_model.h"
#include "robot/perception/percepts.h"
#include "robot/vision/colour_table.h"
#include "robot/vision/image.h"
#include "teamcomm/team_report.h"

namespace legged::robot {

class Behaviour;  // robot/behaviour/behaviour.h

// Joint values (radians), leg order front-left, front-right, rear-left,
// rear-right; per leg rotator, shoulder, knee.
struct JointAngles {
  std::array<double, 12> leg_rad{};
  double head_tilt_rad = 0.0;
  double head_pan_rad = 0.0;
  double head_roll_rad = 0.0;
  double mouth_rad = 0.0;
};

// The camera's YUV image in image camera mode (empty in blob mode):
// width x height pixels, Y U V bytes each, row-major (robot/vision/image.h).
struct CameraImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<uint8_t> yuv;
  bool empty() const { return yuv.empty(); }
};

struct RobotInputs {
  int64_t tick = 0;
  GameState game;
  BlobList blobs;               // the camera's blobs this tick (blob mode); ignored when image is set
  CameraImage image;            // image mode: the brain classifies it and forms the blobs
  JointAngles joints;           // servo readings
  double ir_range_m = 1.501;
  bool chin_switch = false;
  double mouth_load = 0.0;
  // The newest report of each teammate that teamcomm delivered for this
  // tick (own team only, well formed); empty with --teamcomm off.
  std::vector<teamcomm::TeamReport> teammates;
};

// The walk PWalk is asked for, SI per step (one half locus cycle).
struct WalkCommand {
  int walk_type = 1;            // 0 fast trot, 1 trot, 2 kick, 255 head only
  double forward_m_per_step = 0.0;
  double left_m_per_step = 0.0;
  double turn_ccw_rad_per_step = 0.0;
  double step_period_s = 0.64;
  int head_type = 2;            // 0 none, 1 relative, 2 absolute
  double head_tilt_rad = 0.0;
  double head_pan_rad = 0.0;
  double mouth_rad = 0.0;
};

struct Odometry {
  double dx_m = 0.0;            // robot frame at the start of the tick
  double dy_m = 0.0;
  double dheading_rad = 0.0;
};

// The robot's belief, field frame (for RobotStatus).
struct Belief {
  Pose2D pose;
  double pose_confidence = 0.0;   // 0..1000
  bool ball_known = false;
  Vec2 ball_m;
  double ball_confidence = 0.0;   // 0..1000
};

// What the brain saw in one step, for observers (evaluation tools,
// monitors): the blobs it perceived from (given, or formed from the image)
// and what recognition made of them, before any reaction delay.
struct RobotTrace {
  BlobList blobs;
  Percepts percepts;
};

struct RobotOutputs {
  std::array<JointAngles, 5> frames;  // 5 x 8 ms effector frames
  WalkCommand walk;
  Odometry odometry;
  Belief belief;
  std::string skill;                  // what the behaviour is doing, for monitors
  teamcomm::TeamReport team_report;   // what this robot would tell its teammates now
  RobotTrace trace;                   // what this step perceived (no effect on the robot)
};

// The motion stage that turns the WalkCommand into effector frames follows
// TeamConfig::walk.motion: PWalk (robot/motion/pwalk_motion.h, the default;
// worlds move bodies by their legs) or the foundation's thin stage
// (standing legs, odometry = commanded speed, robot/motion/motion.h; for a
// world run with legs off).
class RobotBrain {
 public:
  RobotBrain(RobotId id, const TeamConfig& team, const RobotModel& model, const FieldModel& field,
             uint64_t seed);
  // As above, with this behaviour instead of the one TeamConfig::behaviour
  // names (the challenges' behaviour, robot/behaviour/challenge/). Not null.
  RobotBrain(RobotId id, const TeamConfig& team, const RobotModel& model, const FieldModel& field,
             uint64_t seed, std::unique_ptr<Behaviour> behaviour);
  ~RobotBrain();
  RobotBrain(const RobotBrain&) = delete;
  RobotBrain& operator=(const RobotBrain&) = delete;

  RobotOutputs step(const RobotInputs& in);

  // Image camera mode: the colour table the brain classifies images with
  // (robot/vision/default_colour_table.h finds the default). Without one, an
  // input image is not looked at (no blobs). The table is shared, read only.
  void set_colour_table(std::shared_ptr<const vision::ColourTable> table);
  // Before the first step: the robot is put down by hand at a spot it is
  // not told (WorldModel::start_unplaced), as in the seed's challenges.
  void start_unplaced();
  // The classified image of the last step() that had an image (for --dump);
  // empty (null data) before.
  vision::LabelImageView last_labels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace legged::robot
