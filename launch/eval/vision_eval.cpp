#include "launch/eval/vision_eval.h"

#include <algorithm>
#include <cmath>

#include "common/core/rng.h"
#include "robot/core/robot_brain.h"
#include "robot/perception/perceive.h"
#include "robot/vision/frame_vision.h"
#include "tools/frames/scene_sampler.h"
#include "worldsim/camera/image_camera.h"
#include "worldsim/camera/scene_geometry.h"

namespace legged::eval {

namespace {

// The sampler stream of tools/frames/render_set.cpp: view i of a seed is
// the same view render_frames writes as frame i.
constexpr uint64_t kViewStreamBase = 0x0F7A3E00ULL;
constexpr double kBallMatchMinM = 0.15;
constexpr double kBallMatchFraction = 0.25;
constexpr double kRobotMatchMinM = 0.10;
constexpr double kRobotMatchFraction = 0.35;

// Ground position of the viewer's neck joint in the field frame.
Vec2 neck_ground_m(const worldsim::SceneRobot& me, const RobotModel& model) {
  const double c = std::cos(me.pose.heading_rad), s = std::sin(me.pose.heading_rad);
  return {me.pose.x_m + c * model.head.neck_forward_m, me.pose.y_m + s * model.head.neck_forward_m};
}

// A percept's ground position (body frame) in the field frame.
Vec2 to_field(const worldsim::SceneRobot& me, const Vec2& body_m) {
  const double c = std::cos(me.pose.heading_rad), s = std::sin(me.pose.heading_rad);
  return {me.pose.x_m + c * body_m.x - s * body_m.y, me.pose.y_m + s * body_m.x + c * body_m.y};
}

double dist(const Vec2& a, const Vec2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

int visible_pixels(const std::vector<worldsim::VisibleObject>& objects, uint8_t object) {
  int n = 0;
  for (const auto& o : objects) n += o.object == object ? o.pixel_count : 0;
  return n;
}

int uniform_pixels(const std::vector<worldsim::VisibleObject>& objects, int wire) {
  const uint8_t object = static_cast<uint8_t>(worldsim::object_id::kFirstRobot + wire);
  int n = 0;
  for (const auto& o : objects) {
    const bool uniform = o.colour == ColourClass::kRobotRed || o.colour == ColourClass::kRobotBlue;
    n += o.object == object && uniform ? o.pixel_count : 0;
  }
  return n;
}

void score_robots(const worldsim::SceneRobot& me, int viewer, const worldsim::Scene& scene,
                  const std::vector<worldsim::VisibleObject>& objects, const robot::Percepts& p,
                  const RobotModel& model, LevelResult* r) {
  const Vec3 cam = worldsim::camera_pose_for(me, model).position_m;
  for (TeamColour team : {TeamColour::kRed, TeamColour::kBlue}) {
    bool positive = false;
    for (int i = 0; i < kMaxRobots; ++i) {
      const worldsim::SceneRobot& o = scene.robots[i];
      if (i == viewer || !o.on_field || o.id.team != team) continue;
      positive = positive || (uniform_pixels(objects, i) >= kMinRobotPixels &&
                              worldsim::robot_depth_m(model.body, o.pose, cam) <= kRobotRangeM);
    }
    bool correct = false;
    for (const robot::RobotPercept& rp : p.robots) {
      if (rp.team != team) continue;
      ++r->robot_reports;
      const Vec2 seen = to_field(me, rp.object.position_m);
      for (int i = 0; i < kMaxRobots && !correct; ++i) {
        const worldsim::SceneRobot& o = scene.robots[i];
        if (i == viewer || !o.on_field || o.id.team != team || uniform_pixels(objects, i) == 0) continue;
        const double truth_m = worldsim::robot_depth_m(model.body, o.pose, cam);
        const double off_m = worldsim::robot_depth_m(model.body, o.pose, Vec3{seen.x, seen.y, 0.0});
        if (off_m <= std::max(kRobotMatchMinM, kRobotMatchFraction * truth_m)) {
          correct = true;
          r->robot_rel_errors.push_back(std::abs(rp.camera_distance_m - truth_m) / std::max(truth_m, 1e-3));
        }
      }
      r->robot_correct += correct ? 1 : 0;
    }
    if (positive) {
      ++r->robot_positive;
      r->robot_recalled += correct ? 1 : 0;
    }
  }
}

void score_pixels(const worldsim::LabelImage& truth, robot::vision::LabelImageView labels, LevelResult* r) {
  for (size_t i = 0; i < truth.labels.size(); ++i) {
    const int c = static_cast<int>(truth.labels[i]);
    const bool ok = truth.labels[i] == labels.data[i];
    ++r->class_pixels[c];
    r->class_correct[c] += ok ? 1 : 0;
    ++r->confusion[static_cast<size_t>(c)][static_cast<size_t>(labels.data[i])];
    ++r->pixels;
    r->pixels_correct += ok ? 1 : 0;
  }
}

void score_frame(const worldsim::SceneRobot& me, const worldsim::Scene& scene,
                 const std::vector<worldsim::VisibleObject>& objects, const robot::Percepts& p,
                 const FieldModel& field, const RobotModel& model, LevelResult* r) {
  const Vec2 neck = neck_ground_m(me, model);
  // Ball.
  const int ball_px = visible_pixels(objects, worldsim::object_id::kBall);
  const double ball_d = dist(neck, scene.ball_m);
  const bool positive = ball_px >= kMinBallPixels && ball_d <= kBallRangeM;
  bool correct = false;
  if (p.ball.seen) {
    const Vec2 seen = to_field(me, p.ball.position_m);
    correct = ball_px > 0 && dist(seen, scene.ball_m) <= std::max(kBallMatchMinM, kBallMatchFraction * ball_d);
    ++r->ball_detections;
    r->ball_correct += correct ? 1 : 0;
    if (correct) r->ball_rel_errors.push_back(std::abs(p.ball.distance_m - ball_d) / ball_d);
  }
  if (positive) {
    ++r->ball_positive_frames;
    r->ball_recalled += correct ? 1 : 0;
  }
  if (ball_px == 0) {
    ++r->no_ball_frames;
    r->false_ball_frames += p.ball.seen ? 1 : 0;
  }
  // Beacons.
  bool shows_beacon = false, beacon_identified = false;
  for (int beacon = 0; beacon < static_cast<int>(field.beacons().size()); ++beacon) {
    const uint8_t object = static_cast<uint8_t>(worldsim::object_id::kFirstBeacon + beacon);
    int bands = 0;
    for (const auto& o : objects) {
      bands += o.object == object && o.colour != ColourClass::kWhite && o.pixel_count >= kMinBeaconBandPixels ? 1 : 0;
    }
    if (bands < 2) continue;
    shows_beacon = true;
    for (const robot::BeaconPercept& b : p.beacons) beacon_identified = beacon_identified || b.beacon_index == beacon;
  }
  r->beacon_frames += shows_beacon ? 1 : 0;
  r->beacon_frames_identified += beacon_identified ? 1 : 0;
  for (const robot::BeaconPercept& b : p.beacons) {
    const uint8_t object = static_cast<uint8_t>(worldsim::object_id::kFirstBeacon + b.beacon_index);
    if (b.beacon_index < 0 || b.beacon_index >= 6 || visible_pixels(objects, object) == 0) {
      ++r->beacons_misidentified;
      continue;
    }
    ++r->beacons_recognised;
    const double d = dist(neck, field.beacons()[b.beacon_index].position_m);
    r->beacon_rel_errors.push_back(std::abs(b.object.distance_m - d) / d);
    r->beacon_signed_rel_errors.push_back((b.object.distance_m - d) / d);
  }
  // Goals.
  for (auto [percept, colour, object] :
       {std::tuple{&p.yellow_goal, GoalColour::kYellow, worldsim::object_id::kYellowGoal},
        std::tuple{&p.blue_goal, GoalColour::kBlue, worldsim::object_id::kBlueGoal}}) {
    if (!percept->seen) continue;
    if (visible_pixels(objects, object) == 0) {
      ++r->goals_wrong_colour;
      continue;
    }
    ++r->goals_recognised;
    const double d = dist(neck, field.goal_centre_m(colour));
    r->goal_rel_errors.push_back(std::abs(percept->distance_m - d) / d);
  }
}

}  // namespace

double LevelResult::class_accuracy(ColourClass c) const {
  const int i = static_cast<int>(c);
  return class_pixels[i] ? static_cast<double>(class_correct[i]) / class_pixels[i] : -1.0;
}

std::vector<LevelResult> run_vision_eval(const FieldModel& field, const RobotModel& model,
                                         std::shared_ptr<const robot::vision::ColourTable> table,
                                         const robot::RobotDistanceFit& robot_distance,
                                         const VisionEvalParams& params, void (*progress)(int, int)) {
  std::vector<LevelResult> results;
  robot::vision::FrameVision vision(std::move(table));
  worldsim::LabelImage truth;
  std::vector<worldsim::VisibleObject> objects;
  for (size_t level = 0; level < params.lighting.size(); ++level) {
    worldsim::ImageCameraDef def;
    def.width_px = model.camera.width_px;
    def.height_px = model.camera.height_px;
    def.lighting = params.lighting[level];
    def.noise_sigma = params.noise_sigma;
    def.hall_seed = params.hall_seed;
    def.light_warmth = params.light_warmth;
    const worldsim::ImageCamera camera(field, model, def);
    LevelResult r;
    r.lighting = params.lighting[level];
    for (int i = 0; i < params.frames_per_level; ++i) {
      RngStream rng(params.seed, kViewStreamBase + static_cast<uint64_t>(i));
      const tools::SampledView view = tools::sample_view(field, model, &rng);
      const worldsim::YuvFrame frame =
          camera.render(view.scene, view.viewer, params.seed, i, view.angular_speed_radps, &truth, &objects);
      const BlobList& blobs =
          vision.process(robot::vision::YuvImageView{frame.yuv.data(), frame.width, frame.height});
      score_pixels(truth, vision.labels(), &r);
      const worldsim::SceneRobot& me = view.scene.robots[view.viewer];
      robot::JointAngles head;
      head.head_tilt_rad = me.head_tilt_rad;
      head.head_pan_rad = me.head_pan_rad;
      const robot::Percepts percepts = robot::perceive(blobs, head, model, field, robot_distance);
      score_frame(me, view.scene, objects, percepts, field, model, &r);
      score_robots(me, view.viewer, view.scene, objects, percepts, model, &r);
      ++r.frames;
      if (progress && (i + 1) % 50 == 0) progress(static_cast<int>(level), i + 1);
    }
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace legged::eval
