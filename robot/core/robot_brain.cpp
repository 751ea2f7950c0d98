// RobotBrain: perceive -> world model -> behaviour -> motion, one tick at a
// time (contract in robot_brain.h). The percepts the world model sees can lag
// by TeamConfig::reaction.delay_ticks ticks (a team that reacts late); the
// odometry and the game state are never delayed. The world model is the one
// TeamConfig::localisation names (dead reckoning, the seed's method or MCL).
#include "robot/core/robot_brain.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <utility>

#include "common/core/rng.h"
#include "robot/behaviour/behaviour.h"
#include "robot/behaviour/team/team_report_fill.h"
#include "robot/localisation/localised_world_model.h"
#include "robot/motion/motion.h"
#include "robot/motion/pwalk_motion.h"
#include "robot/perception/perceive.h"
#include "robot/vision/frame_vision.h"

namespace legged::robot {

struct RobotBrain::Impl {
  Impl(RobotId id_in, const TeamConfig& team_in, const RobotModel& model_in, const FieldModel& field_in,
       const RobotDistanceFit& robot_distance_in, uint64_t seed, std::unique_ptr<Behaviour> behaviour_in)
      : id(id_in),
        team(team_in),
        model(model_in),
        field(field_in),
        robot_distance(robot_distance_in),
        world(make_world_model(id_in, field_in, team_in.localisation, seed, kTickS)),
        behaviour(behaviour_in ? std::move(behaviour_in) : make_behaviour(id_in, team_in, model_in, field_in)),
        rng(seed, RngEntity::kRobotBase, id_in.wire()),
        reaction_ticks(static_cast<size_t>(std::max(0, team_in.reaction.delay_ticks))) {
    if (team_in.walk.motion == WalkMotion::kPWalk) pwalk = std::make_unique<PWalkMotion>(model_in, team_in.walk);
  }

  RobotId id;
  TeamConfig team;
  RobotModel model;
  FieldModel field;
  RobotDistanceFit robot_distance;
  std::unique_ptr<WorldModel> world;  // chosen by TeamConfig::localisation
  std::unique_ptr<Behaviour> behaviour;  // chosen by TeamConfig::behaviour.kind
  RngStream rng;  // reserved for stochastic behaviour; not drawn from yet
  size_t reaction_ticks;
  std::deque<Percepts> pending;  // percepts waiting out the reaction delay
  Odometry last_odometry;
  std::unique_ptr<PWalkMotion> pwalk;  // null: the thin stage
  // Image mode: the table's vision, and the robot model at the image's
  // resolution (same field of view) for perception.
  std::unique_ptr<vision::FrameVision> vision;
  RobotModel image_model;
  BlobList no_blobs;  // image mode without a colour table
  bool have_labels = false;

  // The blobs to perceive from, and the camera model they are measured in.
  const BlobList& blobs_of(const RobotInputs& in, const RobotModel** camera_model) {
    *camera_model = &model;
    if (in.image.empty()) return in.blobs;
    if (!vision) return no_blobs;
    image_model = model;
    image_model.camera.width_px = in.image.width_px;
    image_model.camera.height_px = in.image.height_px;
    *camera_model = &image_model;
    have_labels = true;
    return vision->process(vision::YuvImageView{in.image.yuv.data(), in.image.width_px, in.image.height_px});
  }
};

RobotBrain::RobotBrain(RobotId id, const TeamConfig& team, const RobotModel& model, const FieldModel& field,
                       const RobotDistanceFit& robot_distance, uint64_t seed)
    : impl_(std::make_unique<Impl>(id, team, model, field, robot_distance, seed, nullptr)) {}

RobotBrain::RobotBrain(RobotId id, const TeamConfig& team, const RobotModel& model, const FieldModel& field,
                       const RobotDistanceFit& robot_distance, uint64_t seed, std::unique_ptr<Behaviour> behaviour)
    : impl_(std::make_unique<Impl>(id, team, model, field, robot_distance, seed, std::move(behaviour))) {}

RobotBrain::~RobotBrain() = default;

RobotOutputs RobotBrain::step(const RobotInputs& in) {
  Impl& s = *impl_;
  const RobotModel* camera_model = nullptr;
  RobotOutputs out;
  out.trace.blobs = s.blobs_of(in, &camera_model);
  out.trace.percepts = perceive(out.trace.blobs, in.joints, in.ir_range_m, *camera_model, s.field, s.robot_distance);
  s.pending.push_back(out.trace.percepts);
  // Until the delay line has filled, the robot has seen nothing yet.
  Percepts percepts;
  if (s.pending.size() > s.reaction_ticks) {
    percepts = std::move(s.pending.front());
    s.pending.pop_front();
  }
  s.world->update(percepts, s.last_odometry, in.game, in.tick);
  out.trace.localiser_update = s.world->localiser_update();
  const BehaviourOutput decision = s.behaviour->decide(s.world->state(), in);
  const MotionOutput motion =
      s.pwalk ? s.pwalk->step(decision.walk) : run_motion(decision.walk, in.joints, s.model, s.team.walk);
  s.last_odometry = motion.odometry;

  out.frames = motion.frames;
  out.walk = decision.walk;
  out.odometry = motion.odometry;
  out.belief = s.world->belief();
  out.skill = decision.skill_label();
  out.team_report =
      team::make_team_report(s.id, in.tick, s.world->state(), out.belief, decision.role, decision.intention, s.field);
  return out;
}

void RobotBrain::start_unplaced() { impl_->world->start_unplaced(); }

void RobotBrain::set_colour_table(std::shared_ptr<const vision::ColourTable> table) {
  impl_->vision = table ? std::make_unique<vision::FrameVision>(std::move(table)) : nullptr;
  impl_->have_labels = false;
}

vision::LabelImageView RobotBrain::last_labels() const {
  return impl_->have_labels && impl_->vision ? impl_->vision->labels() : vision::LabelImageView{};
}

}  // namespace legged::robot
