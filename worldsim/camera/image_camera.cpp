#include "worldsim/camera/image_camera.h"

#include <algorithm>
#include <cmath>

#include "common/core/hash.h"
#include "common/core/rng.h"

namespace legged::worldsim {

namespace {

constexpr double kPiD = 3.14159265358979323846;

// atan2 to within about 0.005 rad: the hall only needs to know which block
// a ray falls in, and std::atan2 per background pixel would cost more than
// the rest of the pixel's work.
double fast_atan2(double y, double x) {
  const double ax = std::fabs(x), ay = std::fabs(y);
  const double mx = std::max(ax, ay);
  if (mx == 0.0) return 0.0;
  const double a = std::min(ax, ay) / mx;
  const double s = a * a;
  double r = ((-0.0464964749 * s + 0.15931422) * s - 0.327622764) * s * a + a;
  if (ay > ax) r = kPiD / 2 - r;
  if (x < 0) r = kPiD - r;
  if (y < 0) r = -r;
  return r;
}

// Weighted choice of a hall colour.
struct Weighted {
  HallColour colour;
  double weight;
};

template <size_t N>
HallColour pick(RngStream& rng, const std::array<Weighted, N>& table) {
  double total = 0;
  for (const Weighted& w : table) total += w.weight;
  double r = rng.uniform() * total;
  for (const Weighted& w : table) {
    if (r < w.weight) return w.colour;
    r -= w.weight;
  }
  return table.back().colour;
}

// Rounds and clamps to 0..255; written as selects so the compiler emits
// minss/maxss instead of branches (the noise loop runs it per channel).
inline uint8_t to_byte(float x) {
  x = x > 0.0f ? x : 0.0f;
  x = x < 255.0f ? x : 255.0f;
  return static_cast<uint8_t>(static_cast<int>(x + 0.5f));
}

// Horizontal motion blur of one row of one channel: each output pixel is
// the mean of the (pixel-constant, edge-replicated) input over a window of
// `len` pixels centred on it. With prefix sums P over the padded row the
// window integral is P[k] + f * row[k] at both ends, and since the window
// slides by whole pixels k advances by one and f stays fixed: O(width), no
// branch, for any length. The three channels of a row are blurred together
// so their prefix sums (each a chain of dependent adds) overlap in time.
struct RowBlur {
  RowBlur(int width, double len) : w(width), inv_len(static_cast<float>(1.0 / len)) {
    pad = static_cast<int>(std::ceil(len / 2)) + 2;
    const double a0 = 0.5 - len / 2 + pad, b0 = 0.5 + len / 2 + pad;  // window ends of x = 0, padded coordinates
    ka = static_cast<int>(std::floor(a0));
    kb = static_cast<int>(std::floor(b0));
    fa = static_cast<float>(a0 - ka);
    fb = static_cast<float>(b0 - kb);
    n = static_cast<size_t>(w) + 2 * pad;
    for (int c = 0; c < 3; ++c) {
      padded[c].resize(n);
      prefix[c].resize(n + 1);
    }
  }
  void apply(std::array<float*, 3> rows) {
    for (int c = 0; c < 3; ++c) {
      const float* row = rows[c];
      std::fill(padded[c].begin(), padded[c].begin() + pad, row[0]);
      std::copy(row, row + w, padded[c].begin() + pad);
      std::fill(padded[c].begin() + pad + w, padded[c].end(), row[w - 1]);
    }
    float* p0 = prefix[0].data();
    float* p1 = prefix[1].data();
    float* p2 = prefix[2].data();
    const float* q0 = padded[0].data();
    const float* q1 = padded[1].data();
    const float* q2 = padded[2].data();
    p0[0] = p1[0] = p2[0] = 0.0f;
    for (size_t k = 0; k < n; ++k) {
      p0[k + 1] = p0[k] + q0[k];
      p1[k + 1] = p1[k] + q1[k];
      p2[k + 1] = p2[k] + q2[k];
    }
    for (int c = 0; c < 3; ++c) {
      const float* pc = prefix[c].data();
      const float* qc = padded[c].data();
      float* row = rows[c];
      for (int x = 0; x < w; ++x) {
        const float hi = pc[x + kb] + fb * qc[x + kb];
        const float lo = pc[x + ka] + fa * qc[x + ka];
        row[x] = (hi - lo) * inv_len;
      }
    }
  }
  int w, pad, ka, kb;
  size_t n = 0;
  float inv_len, fa, fb;
  std::array<std::vector<float>, 3> padded, prefix;
};

}  // namespace

std::string object_name(uint8_t object) {
  if (object == object_id::kCarpet) return "carpet";
  if (object == object_id::kBorder) return "border";
  if (object == object_id::kYellowGoal) return "yellow_goal";
  if (object == object_id::kBlueGoal) return "blue_goal";
  if (object >= object_id::kFirstBeacon && object < object_id::kBall) {
    return "beacon_" + std::to_string(object - object_id::kFirstBeacon);
  }
  if (object == object_id::kBall) return "ball";
  if (object >= object_id::kFirstRobot && object < object_id::kCount) {
    return "robot_" + std::to_string(object - object_id::kFirstRobot);
  }
  return "none";
}

ImageCamera::ImageCamera(const FieldModel& field, const RobotModel& model, const ImageCameraDef& def)
    : field_(field),
      model_([&] {
        RobotModel m = model;
        m.camera.width_px = def.width_px;
        m.camera.height_px = def.height_px;
        return m;
      }()),
      def_(def),
      pinhole_(model_.camera),
      blobs_(field, model_) {
  for (int key = 0; key < static_cast<int>(key_colour_.size()); ++key) {
    const uint8_t object = key_object(static_cast<uint8_t>(key));
    const ColourClass c = key_colour(static_cast<uint8_t>(key));
    key_colour_[key] = lit(c == ColourClass::kUnclassified || object == object_id::kNone ? robot_body_yuv()
                                                                                           : base_yuv(c));
  }

  // The hall: below the horizon its floor, up to 24 degrees people and
  // stands (skin, clothes, the orange-ish shirts), above that walls.
  using H = HallColour;
  const std::array<Weighted, 4> floor_mix{{{H::kFloor, 0.6}, {H::kGreyDark, 0.2}, {H::kBrown, 0.1}, {H::kBlack, 0.1}}};
  const std::array<Weighted, 10> people_mix{{{H::kNavy, 0.15},
                                             {H::kBlack, 0.1},
                                             {H::kBrown, 0.1},
                                             {H::kSkin, 0.12},
                                             {H::kSkinDark, 0.08},
                                             {H::kOrangeish, 0.1},
                                             {H::kGreyDark, 0.1},
                                             {H::kBeige, 0.1},
                                             {H::kWood, 0.05},
                                             {H::kGreyLight, 0.1}}};
  const std::array<Weighted, 5> wall_mix{
      {{H::kGreyLight, 0.4}, {H::kBeige, 0.25}, {H::kWood, 0.1}, {H::kGreyDark, 0.15}, {H::kOrangeish, 0.1}}};
  RngStream rng(def_.hall_seed, RngEntity::kWorldCamera, 0x4A11);
  for (int a = 0; a < kHallAzimuthBins; ++a) {
    // A referee's or spectator's bare arm: a skin column just above the walls.
    const bool arm = rng.bernoulli(0.12);
    for (int e = 0; e < kHallElevationBins; ++e) {
      const double elev_deg = -30.0 + 6.0 * e + 3.0;
      HallColour c;
      if (elev_deg < 0.0) {
        c = pick(rng, floor_mix);
      } else if (elev_deg < 24.0) {
        c = arm && elev_deg < 18.0 ? H::kSkin : pick(rng, people_mix);
      } else {
        c = pick(rng, wall_mix);
      }
      hall_[static_cast<size_t>(a) * kHallElevationBins + e] = lit(hall_yuv(c));
    }
  }

  RngStream noise_rng(0x5EEDCA3E, RngEntity::kWorldCamera, 0x0A15E);
  double sum = 0, sum2 = 0;
  std::array<double, kNoiseTableSize> raw{};
  for (double& r : raw) {
    r = noise_rng.normal();
    sum += r;
    sum2 += r * r;
  }
  const double mean = sum / kNoiseTableSize;
  const double sd = std::sqrt(sum2 / kNoiseTableSize - mean * mean);
  for (int k = 0; k < kNoiseTableSize; ++k) unit_normal_[k] = static_cast<float>((raw[k] - mean) / sd);
}

Yuv ImageCamera::lit(Yuv c) const {
  const float l = static_cast<float>(def_.lighting);
  const float chroma = static_cast<float>(1.0 - def_.chroma_compression * (1.0 - def_.lighting));
  return {c.y * l, 128.0f + (c.u - 128.0f) * chroma, 128.0f + (c.v - 128.0f) * chroma};
}

Yuv ImageCamera::hall_colour(double azimuth_rad, double elevation_rad) const {
  int a = static_cast<int>(std::floor((azimuth_rad + kPiD) * (kHallAzimuthBins / (2 * kPiD))));
  a = ((a % kHallAzimuthBins) + kHallAzimuthBins) % kHallAzimuthBins;
  int e = static_cast<int>(std::floor((elevation_rad * 180.0 / kPiD + 30.0) / 6.0));
  e = std::clamp(e, 0, kHallElevationBins - 1);
  return hall_[static_cast<size_t>(a) * kHallElevationBins + e];
}

YuvFrame ImageCamera::render(const Scene& scene, int viewer_wire_id, uint64_t seed, int64_t tick,
                             double angular_speed_radps, LabelImage* truth,
                             std::vector<VisibleObject>* objects) const {
  const Canvas canvas = blobs_.render_canvas(scene, viewer_wire_id);
  const int w = canvas.width(), h = canvas.height();
  const size_t n = static_cast<size_t>(w) * h;
  const std::vector<uint8_t>& keys = canvas.keys();

  const CameraPose pose = camera_pose_for(scene.robots.at(static_cast<size_t>(viewer_wire_id)), model_);
  const Mat3& r = pose.camera_to_field;
  // Ball disc in the image, for shading.
  const double ball_r = field_.def().ball_diameter_m / 2;
  const Vec3 ball_cam = Projector(pose, pinhole_).to_camera({scene.ball_m.x, scene.ball_m.y, ball_r});
  const bool shade_ball = def_.ball_shading && ball_cam.z > kNearPlaneM;
  double ball_u = 0, ball_v = 0, inv_ru = 0, inv_rv = 0;
  if (shade_ball) {
    ball_u = pinhole_.u(ball_cam);
    ball_v = pinhole_.v(ball_cam);
    inv_ru = ball_cam.z / (pinhole_.fx * ball_r);
    inv_rv = ball_cam.z / (pinhole_.fy * ball_r);
  }

  // Planar float channels (Y, U, V) so blur and noise run per channel.
  std::vector<float> chan(3 * n);
  float* cy = chan.data();
  float* cu = cy + n;
  float* cv = cu + n;
  // The hall's azimuth and elevation are sampled every kHallStep columns of
  // a row and interpolated between: exact enough for blocks of 3 x 6
  // degrees, and a quarter of the trigonometry.
  constexpr int kHallStep = 4;
  const int samples = (w - 1) / kHallStep + 2;
  std::vector<double> az(static_cast<size_t>(samples)), el(static_cast<size_t>(samples));
  for (int j = 0; j < h; ++j) {
    const uint8_t* row_keys = keys.data() + static_cast<size_t>(j) * w;
    const double ray_y = (j + 0.5 - h / 2.0) / pinhole_.fy;
    bool sampled = false;  // the row's hall samples, made at its first hall pixel
    auto sample_row = [&] {
      for (int q = 0; q < samples; ++q) {
        const double ray_x = (q * kHallStep + 0.5 - w / 2.0) / pinhole_.fx;
        const Vec3 d{r.m[0] * ray_x + r.m[1] * ray_y + r.m[2], r.m[3] * ray_x + r.m[4] * ray_y + r.m[5],
                     r.m[6] * ray_x + r.m[7] * ray_y + r.m[8]};
        double a = fast_atan2(d.y, d.x);
        if (q > 0) {  // unwrap, so interpolation never crosses the +-pi seam the long way
          while (a - az[q - 1] > kPiD) a -= 2 * kPiD;
          while (a - az[q - 1] < -kPiD) a += 2 * kPiD;
        }
        az[q] = a;
        el[q] = fast_atan2(d.z, std::sqrt(d.x * d.x + d.y * d.y));
      }
      sampled = true;
    };
    for (int i = 0; i < w; ++i) {
      const size_t k = static_cast<size_t>(j) * w + i;
      const uint8_t key = row_keys[i];
      Yuv c;
      if (key_object(key) == object_id::kNone) {
        if (!sampled) sample_row();
        const int q = i / kHallStep;
        const double t = static_cast<double>(i % kHallStep) / kHallStep;
        c = hall_colour(az[q] + t * (az[q + 1] - az[q]), el[q] + t * (el[q + 1] - el[q]));
      } else {
        c = key_colour_[key];
        if (shade_ball && key_object(key) == object_id::kBall) {
          const double dx = (i + 0.5 - ball_u) * inv_ru, dy = (j + 0.5 - ball_v) * inv_rv;
          const double r2 = std::min(1.0, dx * dx + dy * dy);
          const float s = static_cast<float>(1.0 - 0.30 * r2 - 0.20 * std::max(0.0, dy));
          c = {c.y * s, 128.0f + (c.u - 128.0f) * s, 128.0f + (c.v - 128.0f) * s};
        }
      }
      cy[k] = c.y;
      cu[k] = c.u;
      cv[k] = c.v;
    }
  }

  const double blur_px = std::min(def_.max_blur_px, std::fabs(angular_speed_radps) * blur_px_per_radps());
  if (blur_px > 0.05) {
    RowBlur blur(w, blur_px);
    for (int j = 0; j < h; ++j) {
      const size_t at = static_cast<size_t>(j) * w;
      blur.apply({cy + at, cu + at, cv + at});
    }
  }

  YuvFrame frame;
  frame.width = w;
  frame.height = h;
  frame.yuv.resize(3 * n);
  uint8_t* out = frame.yuv.data();
  if (def_.noise_sigma > 0.0) {
    Fnv1a64 id;
    id.add(static_cast<uint64_t>(RngEntity::kWorldCamera));
    id.add(static_cast<uint64_t>(viewer_wire_id));
    id.add(tick);
    RngStream rng(seed, id.value());
    const float sigma = static_cast<float>(def_.noise_sigma);
    constexpr uint64_t kMask = kNoiseTableSize - 1;
    for (size_t k = 0; k < n; ++k) {
      const uint64_t bits = rng.next_u64();  // three 12-bit table indices
      out[3 * k] = to_byte(cy[k] + sigma * unit_normal_[bits & kMask]);
      out[3 * k + 1] = to_byte(cu[k] + sigma * unit_normal_[(bits >> 12) & kMask]);
      out[3 * k + 2] = to_byte(cv[k] + sigma * unit_normal_[(bits >> 24) & kMask]);
    }
  } else {
    for (size_t k = 0; k < n; ++k) {
      out[3 * k] = to_byte(cy[k]);
      out[3 * k + 1] = to_byte(cu[k]);
      out[3 * k + 2] = to_byte(cv[k]);
    }
  }

  if (truth != nullptr) {
    truth->width = w;
    truth->height = h;
    truth->labels = canvas.labels();
  }
  if (objects != nullptr) {
    objects->clear();
    constexpr int kKeys = object_id::kCount * kColourClassCount;
    std::array<VisibleObject, kKeys> acc{};
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        const uint8_t key = keys[static_cast<size_t>(j) * w + i];
        if (key_object(key) == object_id::kNone) continue;
        VisibleObject& o = acc[key];
        if (o.pixel_count == 0) {
          o.object = key_object(key);
          o.colour = key_colour(key);
          o.x_min_px = o.x_max_px = i;
          o.y_min_px = o.y_max_px = j;
        }
        ++o.pixel_count;
        o.x_min_px = std::min(o.x_min_px, i);
        o.x_max_px = std::max(o.x_max_px, i);
        o.y_max_px = j;
      }
    }
    for (const VisibleObject& o : acc) {
      if (o.pixel_count > 0) objects->push_back(o);
    }
  }
  return frame;
}

}  // namespace legged::worldsim
