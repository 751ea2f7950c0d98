#include "tools/robot_distance_fit/robot_samples.h"

#include <cmath>

#include "common/core/rng.h"
#include "robot/vision/frame_vision.h"
#include "worldsim/camera/image_camera.h"
#include "worldsim/camera/scene_geometry.h"

namespace legged::tools {

namespace {

constexpr uint64_t kSampleStreamBase = 0x4A11B07ULL;
constexpr int kMaxRedraws = 100;

// Places the viewer and one target; false when the target left the field.
bool place(const FieldModel& field, const RobotModel& model, const RobotSampleParams& p, RngStream* rng,
           worldsim::Scene* scene, int* target) {
  const double hl = field.half_length_m(), hw = field.half_width_m();
  for (int i = 0; i < kMaxRobots; ++i) {
    worldsim::SceneRobot& r = scene->robots[i];
    r.id = *RobotId::from_wire(static_cast<uint32_t>(i));
    r.on_field = false;
    r.pose = {0.0, 0.0, 0.0};
  }
  worldsim::SceneRobot& me = scene->robots[0];
  me.on_field = true;
  me.pose = {rng->uniform(-hl + 0.2, hl - 0.2), rng->uniform(-hw + 0.2, hw - 0.2), rng->uniform(-kPi, kPi)};
  me.head_pan_rad = rng->uniform(-0.6, 0.6);
  me.head_tilt_rad = rng->uniform(-0.45, 0.0);
  *target = 1 + static_cast<int>(rng->below(kMaxRobots - 1));
  worldsim::SceneRobot& t = scene->robots[*target];
  const worldsim::CameraPose cam = worldsim::camera_pose_for(me, model);
  const double centre_m = rng->uniform(p.min_centre_m, p.max_centre_m);
  const double bearing = me.pose.heading_rad + me.head_pan_rad + rng->uniform(-p.max_bearing_rad, p.max_bearing_rad);
  t.on_field = true;
  t.pose = {cam.position_m.x + centre_m * std::cos(bearing), cam.position_m.y + centre_m * std::sin(bearing),
            rng->uniform(-kPi, kPi)};
  t.head_tilt_rad = rng->uniform(-0.5, 0.0);
  t.head_pan_rad = rng->uniform(-0.5, 0.5);
  // The ball out of the way, in a far corner from the target.
  scene->ball_m = {t.pose.x_m > 0 ? -hl + 0.1 : hl - 0.1, t.pose.y_m > 0 ? -hw + 0.1 : hw - 0.1};
  const bool inside = std::abs(t.pose.x_m) < hl - 0.1 && std::abs(t.pose.y_m) < hw - 0.1;
  const Vec2 gap = Vec2{t.pose.x_m, t.pose.y_m} - me.pose.position();
  return inside && gap.norm() > 0.25;  // bodies do not overlap
}

}  // namespace

std::vector<RobotSample> render_robot_samples(const FieldModel& field, const RobotModel& model,
                                              std::shared_ptr<const robot::vision::ColourTable> table,
                                              const RobotSampleParams& params) {
  std::vector<RobotSample> out;
  robot::vision::FrameVision vision(std::move(table));
  std::vector<std::unique_ptr<worldsim::ImageCamera>> cameras;
  for (double lighting : params.lighting) {
    worldsim::ImageCameraDef def;
    def.width_px = model.camera.width_px;
    def.height_px = model.camera.height_px;
    def.lighting = lighting;
    def.noise_sigma = params.noise_sigma;
    cameras.push_back(std::make_unique<worldsim::ImageCamera>(field, model, def));
  }
  for (int i = 0; i < params.count; ++i) {
    RngStream rng(params.seed, kSampleStreamBase + static_cast<uint64_t>(i));
    worldsim::Scene scene;
    int target = 1;
    for (int k = 0; k < kMaxRedraws && !place(field, model, params, &rng, &scene, &target); ++k) {
    }
    const size_t level = static_cast<size_t>(i) % cameras.size();
    const worldsim::YuvFrame frame = cameras[level]->render(scene, 0, params.seed, i, 0.0);
    const BlobList& blobs = vision.process(robot::vision::YuvImageView{frame.yuv.data(), frame.width, frame.height});
    RobotSample s;
    const worldsim::SceneRobot& t = scene.robots[target];
    s.team = t.id.team;
    s.lighting = params.lighting[level];
    const Vec3 cam = worldsim::camera_pose_for(scene.robots[0], model).position_m;
    s.true_distance_m = worldsim::robot_depth_m(model.body, t.pose, cam);
    s.patches = robot::group_uniform_patches(
        blobs, s.team == TeamColour::kRed ? ColourClass::kRobotRed : ColourClass::kRobotBlue);
    s.whole_in_view = !s.patches.empty() && s.patches.x_min_px > 0 && s.patches.y_min_px > 0 &&
                      s.patches.x_max_px < frame.width - 1 && s.patches.y_max_px < frame.height - 1;
    out.push_back(s);
  }
  return out;
}

}  // namespace legged::tools
