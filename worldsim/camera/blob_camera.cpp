#include "worldsim/camera/blob_camera.h"

#include <algorithm>
#include <cmath>

namespace legged::worldsim {

namespace {

double horizontal_distance(const Vec3& a, const Vec3& b) { return std::hypot(a.x - b.x, a.y - b.y); }

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r.m[i * 3 + j] = a.m[i * 3] * b.m[j] + a.m[i * 3 + 1] * b.m[3 + j] + a.m[i * 3 + 2] * b.m[6 + j];
    }
  }
  return r;
}

// One thing to draw in a depth-sorted group.
struct DrawItem {
  double depth_m;
  int kind;   // group-specific
  int index;  // tie-break, keeps the order deterministic
};

void sort_far_to_near(std::vector<DrawItem>* items) {
  std::sort(items->begin(), items->end(), [](const DrawItem& a, const DrawItem& b) {
    if (a.depth_m != b.depth_m) return a.depth_m > b.depth_m;
    if (a.kind != b.kind) return a.kind < b.kind;
    return a.index < b.index;
  });
}

void draw_face(const Projector& proj, const Face& f, Canvas* canvas) {
  proj.draw_polygon(f.corners_m.data(), 4, f.colour, f.object, canvas);
}

bool ball_in_goal_of(const FieldModel& field, const Vec2& ball, uint8_t goal_object) {
  const bool yellow = goal_object == object_id::kYellowGoal;
  return yellow ? ball.x > field.half_length_m() : ball.x < -field.half_length_m();
}

}  // namespace

CameraPose camera_pose_for(const SceneRobot& robot, const RobotModel& model) {
  const HeadCameraPose head = head_camera_pose(model.head, robot.head_tilt_rad, robot.head_pan_rad, robot.head_roll_rad);
  const double c = std::cos(robot.pose.heading_rad), s = std::sin(robot.pose.heading_rad);
  Mat3 body_to_field;
  body_to_field.m = {c, -s, 0, s, c, 0, 0, 0, 1};
  CameraPose pose;
  pose.position_m = Vec3{robot.pose.x_m, robot.pose.y_m, 0.0} + body_to_field * head.position_m;
  pose.camera_to_field = multiply(body_to_field, head.camera_to_body);
  return pose;
}

BlobCamera::BlobCamera(const FieldModel& field, const RobotModel& model)
    : field_(field), model_(model), pinhole_(model.camera), static_scene_(build_static_scene(field)) {}

Canvas BlobCamera::draw(const Scene& scene, int viewer_wire_id) const {
  Canvas canvas(pinhole_.width_px, pinhole_.height_px);
  const SceneRobot& viewer = scene.robots.at(static_cast<size_t>(viewer_wire_id));
  const Projector proj(camera_pose_for(viewer, model_), pinhole_);
  const Vec3 cam = proj.camera_position_m();
  const double ball_r = field_.def().ball_diameter_m / 2;
  const Vec3 ball{scene.ball_m.x, scene.ball_m.y, ball_r};

  // 1. Ground.
  proj.draw_polygon(static_scene_.carpet_m.data(), static_cast<int>(static_scene_.carpet_m.size()),
                    ColourClass::kFieldGreen, object_id::kCarpet, &canvas);
  for (const Face& f : static_scene_.goal_floors) draw_face(proj, f, &canvas);

  // 2. Beacons and goal walls, far to near; goal walls in front of a ball in
  //    their goal wait for the ball.
  constexpr int kBeaconItem = 0, kGoalItem = 1, kBallItem = 2, kRobotItem = 3;
  std::vector<DrawItem> far_items, near_items;
  std::array<std::array<Face, 3>, 6> beacons;
  far_items.reserve(beacons.size() + static_scene_.goal_faces.size());
  near_items.reserve(static_scene_.goal_faces.size() + 1 + kMaxRobots);
  for (int b = 0; b < static_cast<int>(beacons.size()); ++b) {
    beacons[b] = beacon_faces(field_, b, cam);
    far_items.push_back({horizontal_distance(cam, beacons[b][0].centre_m), kBeaconItem, b});
  }
  const double ball_depth = horizontal_distance(cam, ball) - ball_r;
  const auto& goal_faces = static_scene_.goal_faces;
  for (int g = 0; g < static_cast<int>(goal_faces.size()); ++g) {
    const Face& f = goal_faces[g];
    const double depth = horizontal_distance(cam, f.centre_m);
    const double side_cam = f.normal.dot(cam - f.centre_m), side_ball = f.normal.dot(ball - f.centre_m);
    if (ball_in_goal_of(field_, scene.ball_m, f.object) && side_cam * side_ball < 0.0) {
      near_items.push_back({std::min(depth, ball_depth - 1e-6), kGoalItem, g});
    } else {
      far_items.push_back({depth, kGoalItem, g});
    }
  }
  sort_far_to_near(&far_items);
  for (const DrawItem& it : far_items) {
    if (it.kind == kBeaconItem) {
      for (const Face& f : beacons[it.index]) draw_face(proj, f, &canvas);
    } else {
      draw_face(proj, goal_faces[it.index], &canvas);
    }
  }

  // 3. Border walls.
  for (const Face& f : static_scene_.border_walls) draw_face(proj, f, &canvas);

  // 4. Ball and robots, far to near.
  near_items.push_back({ball_depth, kBallItem, 0});
  for (int i = 0; i < kMaxRobots; ++i) {
    const SceneRobot& r = scene.robots[i];
    if (i == viewer_wire_id || !r.on_field) continue;
    near_items.push_back({robot_depth_m(model_.body, r.pose, cam), kRobotItem, i});
  }
  sort_far_to_near(&near_items);
  std::vector<Face> faces;
  faces.reserve(9);  // a box shows at most four sides (two faces each) and its top
  for (const DrawItem& it : near_items) {
    if (it.kind == kBallItem) {
      proj.draw_sphere(ball, ball_r, ColourClass::kOrange, object_id::kBall, &canvas);
    } else if (it.kind == kGoalItem) {
      draw_face(proj, goal_faces[it.index], &canvas);
    } else {
      const SceneRobot& r = scene.robots[it.index];
      faces.clear();
      robot_faces(model_.body, r.id, r.pose, cam, &faces);
      // Among one box's front faces none hides another; the top goes last.
      for (const Face& f : faces) draw_face(proj, f, &canvas);
    }
  }
  return canvas;
}

LabelImage BlobCamera::render_labels(const Scene& scene, int viewer_wire_id) const {
  const Canvas canvas = draw(scene, viewer_wire_id);
  LabelImage img;
  img.width = canvas.width();
  img.height = canvas.height();
  img.labels = canvas.labels();
  return img;
}

BlobList BlobCamera::render_blobs(const Scene& scene, int viewer_wire_id) const {
  const Canvas canvas = draw(scene, viewer_wire_id);
  struct Acc {
    uint32_t count = 0;
    int x_min = 0, y_min = 0, x_max = 0, y_max = 0;
    uint64_t sum_2x = 0, sum_y = 0;  // twice the x index sum (runs add (x0+x1)*len)
  };
  constexpr int kKeys = object_id::kCount * kColourClassCount;
  std::array<Acc, kKeys> acc;
  const std::vector<uint8_t>& keys = canvas.keys();
  const int w = canvas.width(), h = canvas.height();
  // One pass in runs of equal keys: a row holds only a handful of runs.
  for (int y = 0; y < h; ++y) {
    const uint8_t* row = keys.data() + static_cast<size_t>(y) * w;
    int x = 0;
    while (x < w) {
      const uint8_t key = row[x];
      const int x0 = x;
      while (x < w && row[x] == key) ++x;
      if (key_object(key) == object_id::kNone || key_colour(key) == ColourClass::kUnclassified) continue;
      const int x1 = x - 1, len = x - x0;
      Acc& a = acc[key];
      if (a.count == 0) {
        a.x_min = x0;
        a.x_max = x1;
        a.y_min = a.y_max = y;
      } else {
        a.x_min = std::min(a.x_min, x0);
        a.x_max = std::max(a.x_max, x1);
        a.y_max = y;  // rows arrive in order
      }
      a.count += static_cast<uint32_t>(len);
      a.sum_2x += static_cast<uint64_t>(x0 + x1) * static_cast<uint64_t>(len);
      a.sum_y += static_cast<uint64_t>(y) * static_cast<uint64_t>(len);
    }
  }
  BlobList blobs;
  for (int key = 0; key < kKeys; ++key) {
    const Acc& a = acc[key];
    if (a.count == 0) continue;
    Blob b;
    b.colour = key_colour(static_cast<uint8_t>(key));
    b.x_min_px = a.x_min;
    b.y_min_px = a.y_min;
    b.x_max_px = a.x_max;
    b.y_max_px = a.y_max;
    b.pixel_count = a.count;
    b.centroid_x_px = static_cast<double>(a.sum_2x) / (2.0 * a.count) + 0.5;
    b.centroid_y_px = static_cast<double>(a.sum_y) / a.count + 0.5;
    blobs.push_back(b);
  }
  return blobs;
}

}  // namespace legged::worldsim
