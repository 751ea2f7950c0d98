#include "robot/perception/perceive.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <vector>

#include "robot/perception/camera_view.h"
#include "robot/perception/robots/recognise_robots.h"
#include "robot/perception/sanity_checks.h"

namespace legged::robot {
namespace {

// One-sigma pixel errors of the measurements, for weighting the two ball
// distance estimates: an extent measured from a bounding box of sampled
// pixels is off by up to a pixel; a centre by a fraction of one.
constexpr double kExtentSigmaPx = 0.4;
constexpr double kCentroidSigmaPx = 0.25;
constexpr double kEdgeSigmaPx = 0.35;
// A disc's sampled pixel count varies by about this times the square root
// of its perimeter in pixels.
constexpr double kCountSigmaPerSqrtPerimeter = 0.5;
// Below this fill of its bounding ellipse a ball blob is taken as occluded
// and its pixel count is not used for its size.
constexpr double kMinFillForArea = 0.75;
// Blobs smaller than this (larger extent, pixels) are centred by centroid.
constexpr int kSmallBlobPx = 12;
// Rays flatter than this cannot be intersected with a plane usefully.
constexpr double kMinRayDepressionRad = 0.01;

struct Clip {
  bool left, right, top, bottom;
};

Clip clip_of(const Blob& b, const CameraView& view) {
  return {b.x_min_px <= 0, b.x_max_px >= view.width_px() - 1, b.y_min_px <= 0,
          b.y_max_px >= view.height_px() - 1};
}

// Continuous image coordinate of a blob centroid given in pixel-index units.
double centre_u(const Blob& b) { return b.centroid_x_px; }
double centre_v(const Blob& b) { return b.centroid_y_px; }

// The image coordinate of the direction halfway (in angle) between two
// image edges: for a sphere, the image of its centre along that axis.
double angular_midpoint(double lo_px, double hi_px, double centre_px, double f_px) {
  const double a = std::atan((lo_px - centre_px) / f_px), b = std::atan((hi_px - centre_px) / f_px);
  return centre_px + f_px * std::tan(0.5 * (a + b));
}

std::vector<int> indices_by_size(const BlobList& blobs, ColourClass colour) {
  std::vector<int> idx;
  for (int i = 0; i < static_cast<int>(blobs.size()); ++i) {
    if (blobs[i].colour == colour && blobs[i].pixel_count > 0) idx.push_back(i);
  }
  // Bounding-box size first (seed 4.2.3), pixels next, index last: a total order.
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {
    const long area_a = static_cast<long>(blobs[a].width_px()) * blobs[a].height_px();
    const long area_b = static_cast<long>(blobs[b].width_px()) * blobs[b].height_px();
    if (area_a != area_b) return area_a > area_b;
    return blobs[a].pixel_count > blobs[b].pixel_count;
  });
  return idx;
}

// ---------------------------------------------------------------- ball ---

struct BallMeasurement {
  ObjectPercept percept;
  double ray_elevation_rad = 0.0;  // of the ray through the blob's centre, from the camera
};

std::optional<BallMeasurement> measure_ball(const Blob& b, const CameraView& view, double radius_m) {
  const Clip clip = clip_of(b, view);
  const double cx = view.width_px() / 2.0, cy = view.height_px() / 2.0;
  const bool h_whole = !clip.left && !clip.right, v_whole = !clip.top && !clip.bottom;
  // The centre: a small blob's centroid averages many pixels' quantisation;
  // a big one's edges give the sphere centre without the perspective shift
  // of the silhouette's centroid.
  const bool small = std::max(b.width_px(), b.height_px()) < kSmallBlobPx;
  const double u = h_whole && !small ? angular_midpoint(b.x_min_px, b.x_max_px + 1.0, cx, view.fx()) : centre_u(b);
  const double v = v_whole && !small ? angular_midpoint(b.y_min_px, b.y_max_px + 1.0, cy, view.fy()) : centre_v(b);
  const Vec3 dir = view.ray(u, v);
  const double dir_h = std::hypot(dir.x, dir.y);
  const Vec3 cam = view.position_m();

  double weight_sum = 0.0, weighted_s = 0.0;
  auto add = [&](double s_m, double sigma_m) {
    if (!(s_m > 0.0) || !(sigma_m > 0.0)) return;
    const double w = 1.0 / (sigma_m * sigma_m);
    weight_sum += w;
    weighted_s += w * s_m;
  };
  // Horizontal distance of a sphere whose angular diameter is `angle_rad`.
  auto from_angle = [&](double angle_rad) { return radius_m / std::sin(0.5 * angle_rad) * dir_h; };

  // Size (1): the larger uncut bounding-box extent is the angular diameter.
  double extent_rad = 0.0, extent_px = 0.0;
  if (h_whole) {
    extent_rad = angle_between(view.ray(b.x_min_px, v), view.ray(b.x_max_px + 1.0, v));
    extent_px = b.width_px();
  }
  if (v_whole) {
    const double a = angle_between(view.ray(u, b.y_min_px), view.ray(u, b.y_max_px + 1.0));
    if (a > extent_rad) {
      extent_rad = a;
      extent_px = b.height_px();
    }
  }
  if (extent_rad > 0.0) {
    const double s = from_angle(extent_rad);
    add(s, s * kExtentSigmaPx / extent_px);
  }
  // Size (2): the pixel count of a whole, unoccluded disc (its fill of the
  // bounding ellipse near 1) is the silhouette's solid angle, 2*pi*(1 -
  // cos(angular radius)), in pixels of (cos^3 off-axis)/(fx*fy) steradians.
  const double ellipse_px = kPi * (b.width_px() / 2.0) * (b.height_px() / 2.0);
  const double fill = b.pixel_count / ellipse_px;
  if (h_whole && v_whole && fill > kMinFillForArea) {
    const double off_axis_cos = view.camera_axis_cos(u, v);
    const double solid_sr = b.pixel_count * off_axis_cos * off_axis_cos * off_axis_cos / (view.fx() * view.fy());
    const double half_angle = std::acos(std::clamp(1.0 - solid_sr / (2.0 * kPi), -1.0, 1.0));
    const double s = from_angle(2.0 * half_angle);
    const double radius_px = std::sqrt(b.pixel_count / kPi);
    const double count_sigma = kCountSigmaPerSqrtPerimeter * std::sqrt(2.0 * kPi * radius_px);
    add(s, s * 0.5 * count_sigma / b.pixel_count);
  }

  // Ground plane: the ball centre lies radius_m above the carpet.
  const double drop_m = cam.z - radius_m;
  if (drop_m > 0.0) {
    auto plane_sigma = [&](double s, double sigma_px) {
      return (s * s + drop_m * drop_m) / drop_m * (sigma_px / view.fy());
    };
    if (v_whole) {
      const double depression = -elevation_of(dir);
      if (depression > kMinRayDepressionRad) {
        const double s = drop_m / std::tan(depression);
        add(s, plane_sigma(s, small ? kCentroidSigmaPx : kEdgeSigmaPx));
      }
    } else if (!clip.bottom) {
      // The bottom edge ray is tangent below the centre: the centre is
      // radius/sin(depression) beyond where the ray meets the centre plane.
      const double depression = -elevation_of(view.ray(u, b.y_max_px + 1.0));
      if (depression > kMinRayDepressionRad) {
        const double s = drop_m / std::tan(depression) + radius_m / std::sin(depression);
        add(s, plane_sigma(s, kEdgeSigmaPx));
      }
    } else if (!clip.top) {
      const double depression = -elevation_of(view.ray(u, b.y_min_px));
      if (depression > kMinRayDepressionRad) {
        const double s = drop_m / std::tan(depression) - radius_m / std::sin(depression);
        add(s, plane_sigma(s, kEdgeSigmaPx));
      }
    }
  }
  if (weight_sum <= 0.0) return std::nullopt;

  BallMeasurement m;
  view.measure_point(view.point_at_horizontal(dir, weighted_s / weight_sum), &m.percept);
  m.percept.seen = true;
  m.percept.confidence = std::min(1000.0, 1000.0 * fill);
  m.ray_elevation_rad = elevation_of(dir);
  return m;
}

// ------------------------------------------------------------- beacons ---

bool is_beacon_partner_colour(ColourClass c) {
  return c == ColourClass::kYellow || c == ColourClass::kBlue || c == ColourClass::kGreen;
}

// Whether two blobs look like the two bands of one beacon: directly above
// one another, of similar width, with close centroids (seed 4.2.1).
bool stacked_bands(const Blob& a, const Blob& b) {
  const double wa = a.width_px(), wb = b.width_px();
  const double w_max = std::max(wa, wb);
  if (std::min(wa, wb) < 0.5 * w_max && std::abs(wa - wb) > 2.0) return false;
  if (std::abs(a.centroid_x_px - b.centroid_x_px) > 0.5 * w_max + 1.0) return false;
  const Blob& upper = a.centroid_y_px <= b.centroid_y_px ? a : b;
  const Blob& lower = a.centroid_y_px <= b.centroid_y_px ? b : a;
  const int gap_px = lower.y_min_px - upper.y_max_px - 1;
  const double h_max = std::max(upper.height_px(), lower.height_px());
  return gap_px >= -2 && gap_px <= std::max(2.0, 0.5 * h_max);
}

std::optional<ObjectPercept> measure_beacon(const Blob& upper, const Blob& lower,
                                            const CameraView& view, const FieldDef& def) {
  const bool top_cut = upper.y_min_px <= 0, bottom_cut = lower.y_max_px >= view.height_px() - 1;
  double y_top = upper.y_min_px, y_bottom = lower.y_max_px + 1.0;
  double z_bottom = def.beacon_base_m, z_top = def.beacon_base_m + 2.0 * def.beacon_band_m;
  if (top_cut && bottom_cut) return std::nullopt;
  if (top_cut) {  // only the lower band is whole
    y_top = lower.y_min_px;
    z_top = def.beacon_base_m + def.beacon_band_m;
  } else if (bottom_cut) {  // only the upper band is whole
    y_bottom = upper.y_max_px + 1.0;
    z_bottom = def.beacon_base_m + def.beacon_band_m;
  }
  const double mass = static_cast<double>(upper.pixel_count) + lower.pixel_count;
  const double u = (centre_u(upper) * upper.pixel_count + centre_u(lower) * lower.pixel_count) / mass;
  const double span = elevation_of(view.ray(u, y_top)) - elevation_of(view.ray(u, y_bottom));
  if (!(span > 0.0)) return std::nullopt;
  // The silhouette's top and bottom come from the near surface.
  const double s = horizontal_distance_from_span(view.position_m().z, z_bottom, z_top, span) +
                   def.beacon_diameter_m / 2.0;
  ObjectPercept p;
  view.measure_point(view.point_at_horizontal(view.ray(u, 0.5 * (y_top + y_bottom)), s), &p);
  p.seen = true;
  const double side_px = std::max(0.5 * (upper.width_px() + lower.width_px()),
                                  0.5 * (upper.height_px() + lower.height_px()));
  p.confidence = std::min(1000.0, 1000.0 * mass / (2.0 * side_px * side_px));
  return p;
}

int beacon_index_for(const FieldModel& field, ColourClass top, ColourClass bottom) {
  const auto& beacons = field.beacons();
  for (int i = 0; i < static_cast<int>(beacons.size()); ++i) {
    if (beacons[i].top == top && beacons[i].bottom == bottom) return i;
  }
  return -1;
}

// --------------------------------------------------------------- goals ---

std::optional<ObjectPercept> measure_goal(const Blob& b, const CameraView& view, const FieldDef& def) {
  const Clip clip = clip_of(b, view);
  const Vec3 cam = view.position_m();
  const double u = centre_u(b);
  double s = -1.0;
  if (!clip.bottom) {
    const Vec3 d = view.ray(u, b.y_max_px + 1.0);
    if (-elevation_of(d) > kMinRayDepressionRad) s = cam.z / std::tan(-elevation_of(d));
  }
  if (s <= 0.0 && !clip.top) {
    const double e = elevation_of(view.ray(u, b.y_min_px));
    const double rise_m = def.goal_height_m - cam.z;
    if (std::abs(e) > kMinRayDepressionRad && rise_m * e > 0.0) s = rise_m / std::tan(e);
  }
  if (s <= 0.0) return std::nullopt;
  ObjectPercept p;
  view.measure_point(view.point_at_horizontal(view.ray(u, centre_v(b)), s), &p);
  p.seen = true;
  double w = b.width_px(), h = b.height_px();
  if (h < w / 2.0) {
    h = w / 2.0;
  } else {
    w = 2.0 * h;
  }
  p.confidence = std::min(1000.0, 1000.0 * b.pixel_count / (w * h));
  return p;
}

}  // namespace

Percepts perceive(const BlobList& blobs, const JointAngles& head, const RobotModel& model,
                  const FieldModel& field, const RobotDistanceFit& robot_distance) {
  return perceive(blobs, head, model.ir.no_target_m, model, field, robot_distance);
}

Percepts perceive(const BlobList& blobs, const JointAngles& head, double ir_range_m, const RobotModel& model,
                  const FieldModel& field, const RobotDistanceFit& robot_distance) {
  const CameraView view(model, head.head_tilt_rad, head.head_pan_rad, head.head_roll_rad);
  const FieldDef& def = field.def();
  Percepts out;
  std::vector<bool> used(blobs.size(), false);
  std::vector<double> landmark_ray_elevations;
  std::vector<SeenBeaconAzimuth> beacon_azimuths;

  // Beacons: each pink blob with its closest fitting band.
  for (int pink : indices_by_size(blobs, ColourClass::kPink)) {
    int best = -1;
    double best_d2 = 0.0;
    for (int j = 0; j < static_cast<int>(blobs.size()); ++j) {
      if (used[j] || !is_beacon_partner_colour(blobs[j].colour) || blobs[j].pixel_count == 0) continue;
      if (!stacked_bands(blobs[pink], blobs[j])) continue;
      const double dx = blobs[j].centroid_x_px - blobs[pink].centroid_x_px;
      const double dy = blobs[j].centroid_y_px - blobs[pink].centroid_y_px;
      const double d2 = dx * dx + dy * dy;
      if (best < 0 || d2 < best_d2) {
        best = j;
        best_d2 = d2;
      }
    }
    if (best < 0) continue;
    const bool pink_on_top = blobs[pink].centroid_y_px < blobs[best].centroid_y_px;
    const Blob& upper = pink_on_top ? blobs[pink] : blobs[best];
    const Blob& lower = pink_on_top ? blobs[best] : blobs[pink];
    const int beacon = beacon_index_for(field, upper.colour, lower.colour);
    if (beacon < 0) continue;
    auto measured = measure_beacon(upper, lower, view, def);
    if (!measured) continue;
    used[pink] = used[best] = true;
    BeaconPercept bp;
    bp.object = *measured;
    bp.object.blob_index = pink;
    bp.partner_blob_index = best;
    bp.beacon_index = beacon;
    out.beacons.push_back(bp);
    const double mass = static_cast<double>(upper.pixel_count) + lower.pixel_count;
    const double u = (centre_u(upper) * upper.pixel_count + centre_u(lower) * lower.pixel_count) / mass;
    const double v = (centre_v(upper) * upper.pixel_count + centre_v(lower) * lower.pixel_count) / mass;
    landmark_ray_elevations.push_back(elevation_of(view.ray(u, v)));
    beacon_azimuths.push_back({beacon, view.azimuth_rad(u, v)});
  }

  // Goals: the largest remaining blob of each goal colour that is shaped
  // like a goal and stands on the carpet; never both.
  auto largest_unused = [&](ColourClass c) {
    for (int i : indices_by_size(blobs, c)) {
      if (used[i] || !goal_shape_plausible(blobs[i], view.width_px(), view.height_px()) ||
          !sits_on_green(blobs, i, view.height_px())) {
        continue;
      }
      const GoalColour goal_colour = c == ColourClass::kYellow ? GoalColour::kYellow : GoalColour::kBlue;
      if (!within_side_beacons(view.azimuth_rad(centre_u(blobs[i]), centre_v(blobs[i])), goal_colour, field,
                               beacon_azimuths)) {
        continue;
      }
      return i;
    }
    return -1;
  };
  const int yellow = largest_unused(ColourClass::kYellow);
  const int blue = largest_unused(ColourClass::kBlue);
  int goal = yellow >= 0 ? yellow : blue;
  if (yellow >= 0 && blue >= 0 && blobs[blue].pixel_count > blobs[yellow].pixel_count) goal = blue;
  if (goal >= 0) {
    if (auto g = measure_goal(blobs[goal], view, def)) {
      g->blob_index = goal;
      used[goal] = true;
      (blobs[goal].colour == ColourClass::kYellow ? out.yellow_goal : out.blue_goal) = *g;
      landmark_ray_elevations.push_back(
          elevation_of(view.ray(centre_u(blobs[goal]), centre_v(blobs[goal]))));
    }
  }

  // Ball: the biggest orange blob that passes the sanity checks.
  const double radius_m = def.ball_diameter_m / 2.0;
  const double reach_m = ball_reach_m(field);
  for (int i : indices_by_size(blobs, ColourClass::kOrange)) {
    if (more_red_than_orange(blobs, i)) continue;
    if (near_yellow_goal(blobs, i) && !sits_on_green(blobs, i, view.height_px())) continue;
    auto m = measure_ball(blobs[i], view, radius_m);
    if (!m || m->percept.elevation_rad >= kMaxBallElevationRad) continue;
    if (!ball_ray_meets_carpet(-m->ray_elevation_rad, 1.0 / view.fy(), view.position_m().z, radius_m, reach_m)) {
      continue;
    }
    const bool below_landmarks =
        std::all_of(landmark_ray_elevations.begin(), landmark_ray_elevations.end(),
                    [&](double e) { return m->ray_elevation_rad < e; });
    if (!below_landmarks) continue;
    out.ball = m->percept;
    out.ball.blob_index = i;
    break;
  }

  // Robots: one of each team at most (seed 4.3).
  const RobotRecognitionParams robot_params = robot_recognition_params(robot_distance);
  for (TeamColour team : {TeamColour::kRed, TeamColour::kBlue}) {
    if (auto r = recognise_robot(blobs, team, ir_range_m, view, model, robot_params)) out.robots.push_back(*r);
  }
  return out;
}

}  // namespace legged::robot
