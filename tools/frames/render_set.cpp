#include "tools/frames/render_set.h"

#include <cstdio>
#include <memory>

#include "common/core/rng.h"
#include "tools/frames/scene_sampler.h"
#include "worldsim/camera/image_camera.h"

namespace legged::tools {

namespace {

nlohmann::json view_meta(const SampledView& v, uint64_t seed, int64_t tick,
                         const std::vector<worldsim::VisibleObject>& objects) {
  nlohmann::json j;
  j["seed"] = seed;
  j["tick"] = tick;
  j["viewer"] = v.viewer;
  j["angular_speed_radps"] = v.angular_speed_radps;
  const worldsim::SceneRobot& me = v.scene.robots[v.viewer];
  j["camera"] = {{"x_m", me.pose.x_m},
                 {"y_m", me.pose.y_m},
                 {"heading_rad", me.pose.heading_rad},
                 {"head_tilt_rad", me.head_tilt_rad},
                 {"head_pan_rad", me.head_pan_rad}};
  j["ball_m"] = {v.scene.ball_m.x, v.scene.ball_m.y};
  nlohmann::json robots = nlohmann::json::array();
  for (int i = 0; i < kMaxRobots; ++i) {
    const worldsim::SceneRobot& r = v.scene.robots[i];
    if (!r.on_field || i == v.viewer) continue;
    robots.push_back({{"wire_id", i}, {"x_m", r.pose.x_m}, {"y_m", r.pose.y_m}, {"heading_rad", r.pose.heading_rad}});
  }
  j["robots"] = robots;
  nlohmann::json objs = nlohmann::json::array();
  for (const worldsim::VisibleObject& o : objects) {
    objs.push_back({{"object", worldsim::object_name(o.object)},
                    {"colour", colour_class_name(o.colour)},
                    {"pixels", o.pixel_count},
                    {"bbox", {o.x_min_px, o.y_min_px, o.x_max_px, o.y_max_px}}});
  }
  j["objects"] = objs;
  return j;
}

}  // namespace

Expected<FrameSet> render_frame_set(const FieldModel& field, const RobotModel& model, const RenderSetParams& params) {
  if (params.frames < 0) return Status::Error("render: --frames must be >= 0");
  if (params.lighting.empty()) return Status::Error("render: need at least one lighting level");
  for (double l : params.lighting) {
    if (!(l > 0.0 && l <= 2.0)) return Status::Error("render: lighting must be in (0, 2], got " + std::to_string(l));
  }
  if (params.width_px < 8 || params.height_px < 8 || params.width_px > 1024 || params.height_px > 1024) {
    return Status::Error("render: image size must be 8..1024 pixels a side");
  }
  if (params.noise_sigma < 0.0) return Status::Error("render: noise sigma must be >= 0");
  std::vector<std::unique_ptr<worldsim::ImageCamera>> cameras;
  for (double l : params.lighting) {
    worldsim::ImageCameraDef def;
    def.width_px = params.width_px;
    def.height_px = params.height_px;
    def.lighting = l;
    def.noise_sigma = params.noise_sigma;
    cameras.push_back(std::make_unique<worldsim::ImageCamera>(field, model, def));
  }
  FrameSet set;
  set.width = params.width_px;
  set.height = params.height_px;
  set.generator = {{"tool", "render_frames"},
                   {"seed", params.seed},
                   {"frames", params.frames},
                   {"lighting", params.lighting},
                   {"noise_sigma", params.noise_sigma},
                   {"max_angular_speed_radps", params.max_angular_speed_radps}};
  worldsim::LabelImage truth;
  std::vector<worldsim::VisibleObject> objects;
  for (int i = 0; i < params.frames; ++i) {
    RngStream rng(params.seed, 0x0F7A3E00ULL + static_cast<uint64_t>(i));
    const SampledView view = sample_view(field, model, &rng, params.max_angular_speed_radps);
    const size_t li = static_cast<size_t>(i) % params.lighting.size();
    LabelledFrame f;
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d", i);
    f.name = name;
    f.lighting = params.lighting[li];
    worldsim::YuvFrame frame =
        cameras[li]->render(view.scene, view.viewer, params.seed, i, view.angular_speed_radps, &truth, &objects);
    f.yuv = std::move(frame.yuv);
    f.labels = std::move(truth.labels);
    f.meta = view_meta(view, params.seed, i, objects);
    set.frames.push_back(std::move(f));
  }
  return set;
}

}  // namespace legged::tools
