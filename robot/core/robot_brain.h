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
// DATAFLOW. The brain is the only place that includes the stages and wires
// them; the stages share only the types of robot/core/ (sensor_inputs.h,
// walk_command.h, odometry.h, belief.h) and each other's output types.
// In the order step() runs them:
//
//   stage          header                              requires                               provides
//   vision         robot/vision/frame_vision.h         CameraImage, the colour table          BlobList
//                  (image mode only)
//   perception     robot/perception/perceive.h         BlobList, JointAngles (head),          Percepts
//                                                      IR range, RobotModel, FieldModel,
//                                                      the robot distance curve
//   world model    robot/localisation/world_model.h    Percepts (after the reaction delay),   WorldState, Belief
//                  (localised_world_model.h)           the previous tick's Odometry,
//                                                      GameState, tick
//   behaviour      robot/behaviour/behaviour.h         WorldState, BehaviourInputs (Game-     BehaviourOutput
//                                                      State, sensors, teammates' reports;    (WalkCommand, skill,
//                                                      no camera)                             role, intention)
//   motion         robot/motion/pwalk_motion.h         WalkCommand (the thin stage of         MotionOutput (5 effector
//                  (or motion.h)                       motion.h: and JointAngles)             frames, Odometry)
//   team report    robot/behaviour/team/               WorldState, Belief, role, intention    TeamReport
//                  team_report_fill.h
//
// PARAMETERS. Each stage is built with its own definitions from the team
// config (robot/core/team_config.h), not the whole config: the world model
// with LocalisationDef; the behaviour (make_behaviour picks it by
// BehaviourDef::kind) with BehaviourDef and TeamWalkDef's limits, the
// simple baseline with SimpleBehaviourDef and TeamWalkDef; motion with
// TeamWalkDef. The brain itself applies ReactionDef (the percept delay).
// The robot model, the field and the robot distance curve are every
// team's.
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
#include "robot/core/team_config.h"
#include "common/core/blob.h"
#include "common/core/robot_id.h"
#include "common/field/field_model.h"
#include "robot/core/belief.h"
#include "robot/core/odometry.h"
#include "robot/core/sensor_inputs.h"
#include "robot/core/walk_command.h"
#include "robot/perception/percepts.h"
#include "robot/perception/robots/robot_distance.h"
#include "robot/vision/colour_table.h"
#include "robot/vision/image.h"
#include "teamcomm/team_report.h"

namespace legged::robot {

class Behaviour;  // robot/behaviour/behaviour.h

// What the brain saw in one step, for observers (evaluation tools,
// monitors): the blobs it perceived from (given, or formed from the image)
// and what recognition made of them, before any reaction delay.
struct RobotTrace {
  BlobList blobs;
  Percepts percepts;  // perceived this step (the world model gets them after the reaction delay)
  const char* localiser_update = "none";  // WorldModel::localiser_update() of this step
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
// worlds move bodies by their legs) or the thin stage
// (standing legs, odometry = commanded speed, robot/motion/motion.h; for a
// world run with legs off).
//
// robot_distance: the robot recognition's distance curve, the one read from
// configs/vision/robot_distance.yaml (load_robot_distance,
// robot/perception/robots/robot_distance_file.h); copied.
class RobotBrain {
 public:
  RobotBrain(RobotId id, const TeamConfig& team, const RobotModel& model, const FieldModel& field,
             const RobotDistanceFit& robot_distance, uint64_t seed);
  // As above, with this behaviour instead of the one TeamConfig::behaviour
  // names (the challenges' behaviour, robot/behaviour/challenge/). Not null.
  RobotBrain(RobotId id, const TeamConfig& team, const RobotModel& model, const FieldModel& field,
             const RobotDistanceFit& robot_distance, uint64_t seed, std::unique_ptr<Behaviour> behaviour);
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
