#include "worldsim/camera/image_camera.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// Four floats (Y, U, V, unused) moved as one: a painted pixel.
using F4 = float __attribute__((vector_size(16)));

inline F4 load4(const float* p) {
  F4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store4(float* p, F4 v) { std::memcpy(p, &v, sizeof v); }

// Rounds and clamps to 0..255; written as selects so the compiler emits
// minss/maxss instead of branches.
inline uint8_t to_byte(float x) {
  x = x > 0.0f ? x : 0.0f;
  x = x < 255.0f ? x : 255.0f;
  return static_cast<uint8_t>(static_cast<int>(x + 0.5f));
}

// out[m] = to_byte(col[m]) for m < count. The SSE2 path does the same
// float operations four lanes at a time (maxps/minps are the selects of
// to_byte), so the bytes are the same.
void quantize(const float* col, int count, uint8_t* out) {
  int m = 0;
#if defined(__SSE2__)
  const __m128 zero = _mm_setzero_ps(), top = _mm_set1_ps(255.0f), half = _mm_set1_ps(0.5f);
  auto four = [&](int at) {
    const __m128 x = _mm_min_ps(_mm_max_ps(_mm_loadu_ps(col + at), zero), top);
    return _mm_cvttps_epi32(_mm_add_ps(x, half));
  };
  for (; m + 16 <= count; m += 16) {
    const __m128i lo = _mm_packs_epi32(four(m), four(m + 4)), hi = _mm_packs_epi32(four(m + 8), four(m + 12));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + m), _mm_packus_epi16(lo, hi));
  }
#endif
  for (; m < count; ++m) out[m] = to_byte(col[m]);
}

// One row of `w` pixels with sensor noise: out[3i + c] = to_byte(col[3i + c]
// + noise[index]), the Y, U and V indices being bits 0, 12 and 24 of the
// RNG's next number for pixel i (masked: noise has 4096 entries), drawn in
// pixel order. SSE2: four pixels
// (twelve floats) per step, the same float operations as to_byte.
void quantize_noisy(const float* col, int w, const float* noise, RngStream* rng, uint8_t* out) {
  constexpr uint64_t kMask = 4095;
  int i = 0;
#if defined(__SSE2__)
  const __m128 zero = _mm_setzero_ps(), top = _mm_set1_ps(255.0f), half = _mm_set1_ps(0.5f);
  auto q = [&](int at, __m128 n) {
    const __m128 x = _mm_min_ps(_mm_max_ps(_mm_add_ps(_mm_loadu_ps(col + at), n), zero), top);
    return _mm_cvttps_epi32(_mm_add_ps(x, half));
  };
  // The 16-byte store of pixels i..i+3 spills four bytes: two more pixels
  // of the row must follow.
  for (; i + 6 <= w; i += 4) {
    const uint64_t b0 = rng->next_u64(), b1 = rng->next_u64(), b2 = rng->next_u64(), b3 = rng->next_u64();
    auto n = [&](uint64_t b, int shift) { return noise[(b >> shift) & kMask]; };
    const __m128 n0 = _mm_setr_ps(n(b0, 0), n(b0, 12), n(b0, 24), n(b1, 0));
    const __m128 n1 = _mm_setr_ps(n(b1, 12), n(b1, 24), n(b2, 0), n(b2, 12));
    const __m128 n2 = _mm_setr_ps(n(b2, 24), n(b3, 0), n(b3, 12), n(b3, 24));
    const __m128i y = q(3 * i + 8, n2);
    const __m128i bytes = _mm_packus_epi16(_mm_packs_epi32(q(3 * i, n0), q(3 * i + 4, n1)), _mm_packs_epi32(y, y));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 3 * i), bytes);
  }
#endif
  for (; i < w; ++i) {
    const uint64_t bits = rng->next_u64();
    for (int c = 0; c < 3; ++c) out[3 * i + c] = to_byte(col[3 * i + c] + noise[(bits >> (12 * c)) & kMask]);
  }
}

// The end of the run of equal keys starting at row[i], eight keys at a time.
inline int run_end(const uint8_t* row, int i, int w) {
  const uint8_t key = row[i];
  int end = i + 1;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  const uint64_t pattern = 0x0101010101010101ULL * key;
  for (; end + 8 <= w; end += 8) {
    uint64_t word;
    std::memcpy(&word, row + end, sizeof word);
    word ^= pattern;
    if (word != 0) return end + __builtin_ctzll(word) / 8;
  }
#endif
  while (end < w && row[end] == key) ++end;
  return end;
}

// The smallest double x in [lo, hi] with bin(x) >= b, for a non-decreasing
// bin() with bin(lo) < b <= bin(hi): bisection over the doubles in order.
template <typename Bin>
double first_at_least(Bin bin, int b, double lo, double hi) {
  while (true) {
    const double mid = lo + (hi - lo) / 2;
    if (mid <= lo || mid >= hi) break;
    (bin(mid) >= b ? hi : lo) = mid;
  }
  return hi;  // lo and hi are adjacent doubles
}

// Horizontal motion blur of one row: each output pixel is the mean of the
// (pixel-constant, edge-replicated) input over a window of `len` pixels
// centred on it. With prefix sums P over the padded row the window integral
// is P[k] + f * row[k] at both ends, and since the window slides by whole
// pixels k advances by one and f stays fixed: O(width), no branch, for any
// length. The three channels are the lanes of one F4 add per pixel.
struct RowBlur {
  RowBlur(int width, double len) : w(width), inv_len(static_cast<float>(1.0 / len)) {
    pad = static_cast<int>(std::ceil(len / 2)) + 2;
    const double a0 = 0.5 - len / 2 + pad, b0 = 0.5 + len / 2 + pad;  // window ends of x = 0, padded coordinates
    ka = static_cast<int>(std::floor(a0));
    kb = static_cast<int>(std::floor(b0));
    fa = static_cast<float>(a0 - ka);
    fb = static_cast<float>(b0 - kb);
    n = w + 2 * pad;
  }
  // px: n F4 pixels, the row painted at [pad, pad + w); the pads are filled
  // here. prefix: n + 1 F4 of scratch. out: the blurred row as packed
  // Y, U, V floats, 3 * w + 1 of them (the last pixel's store spills one).
  void apply(float* px, float* prefix, float* out) const {
    const F4 first = load4(px + 4 * pad), last = load4(px + 4 * (pad + w - 1));
    for (int k = 0; k < pad; ++k) {
      store4(px + 4 * k, first);
      store4(px + 4 * (pad + w + k), last);
    }
    F4 sum = {0.0f, 0.0f, 0.0f, 0.0f};
    store4(prefix, sum);
    for (int k = 0; k < n; ++k) {
      sum = sum + load4(px + 4 * k);
      store4(prefix + 4 * (k + 1), sum);
    }
    const F4 vfa = {fa, fa, fa, fa}, vfb = {fb, fb, fb, fb}, vinv = {inv_len, inv_len, inv_len, inv_len};
    for (int x = 0; x < w; ++x) {
      const F4 hi = load4(prefix + 4 * (x + kb)) + vfb * load4(px + 4 * (x + kb));
      const F4 lo = load4(prefix + 4 * (x + ka)) + vfa * load4(px + 4 * (x + ka));
      store4(out + 3 * x, (hi - lo) * vinv);
    }
  }
  int w, pad, ka, kb, n;
  float inv_len, fa, fb;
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
      const Yuv lc = lit(hall_yuv(c));
      hall_[static_cast<size_t>(a) * kHallElevationBins + e] = {lc.y, lc.u, lc.v, 0.0f};
    }
  }

  const int w = def_.width_px;
  hall_ray_x_.resize(static_cast<size_t>((w - 1) / kHallStep + 2));
  for (size_t q = 0; q < hall_ray_x_.size(); ++q) {
    hall_ray_x_[q] = (static_cast<int>(q) * kHallStep + 0.5 - w / 2.0) / pinhole_.fx;
  }

  // elevation_bin() is non-decreasing (each floating operation in it is),
  // so a bin starts at one double: elevation_block() compares with those.
  for (int b = 1; b < kHallElevationBins; ++b) {
    elevation_threshold_[b] = first_at_least(elevation_bin, b, -kPiD, kPiD);
  }
  elevation_threshold_[0] = -HUGE_VAL;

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
  const float sigma = static_cast<float>(def_.noise_sigma);
  for (int k = 0; k < kNoiseTableSize; ++k) noise_[k] = sigma * static_cast<float>((raw[k] - mean) / sd);
}

Yuv ImageCamera::lit(Yuv c) const {
  if (def_.light_warmth != 0.0) {
    const float w = static_cast<float>(def_.light_warmth);
    const float du = c.u - 128.0f, dv = c.v - 128.0f;
    const float r = (c.y + 1.402f * dv) * (1.0f + w);
    const float g = c.y - 0.344136f * du - 0.714136f * dv;
    const float b = (c.y + 1.772f * du) * (1.0f - w);
    c.y = 0.299f * r + 0.587f * g + 0.114f * b;
    c.u = 128.0f + (b - c.y) / 1.772f;
    c.v = 128.0f + (r - c.y) / 1.402f;
  }
  const float l = static_cast<float>(def_.lighting);
  const float chroma = static_cast<float>(1.0 - def_.chroma_compression * (1.0 - def_.lighting));
  return {c.y * l, 128.0f + (c.u - 128.0f) * chroma, 128.0f + (c.v - 128.0f) * chroma};
}

int ImageCamera::elevation_bin(double elevation_rad) {
  const int e = static_cast<int>(std::floor((elevation_rad * 180.0 / kPiD + 30.0) / 6.0));
  return std::clamp(e, 0, kHallElevationBins - 1);
}

inline int ImageCamera::azimuth_block(double azimuth_rad) {
  // floor() by int truncation, corrected downwards for negative
  // non-integers; the wrap to 0..kHallAzimuthBins-1 only off the first turn.
  const double x = (azimuth_rad + kPiD) * (kHallAzimuthBins / (2 * kPiD));
  int a = static_cast<int>(x);
  a -= static_cast<double>(a) > x;
  if (a < 0 || a >= kHallAzimuthBins) {
    a %= kHallAzimuthBins;
    if (a < 0) a += kHallAzimuthBins;
  }
  return a;
}

inline int ImageCamera::elevation_block(double elevation_rad) const {
  // elevation_bin() without its two divisions: a guess by multiplication,
  // then moved to the bin whose thresholds bracket the elevation.
  int e = static_cast<int>((elevation_rad * (180.0 / kPiD) + 30.0) * (1.0 / 6.0));
  e = std::clamp(e, 0, kHallElevationBins - 1);
  while (e > 0 && elevation_rad < elevation_threshold_[e]) --e;
  while (e < kHallElevationBins - 1 && elevation_rad >= elevation_threshold_[e + 1]) ++e;
  return e;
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

  const double blur_px = std::min(def_.max_blur_px, std::fabs(angular_speed_radps) * blur_px_per_radps());
  const bool blurred = blur_px > 0.05;
  const RowBlur blur(w, blurred ? blur_px : 1.0);
  const int pad = blurred ? blur.pad : 0;

  const int samples = static_cast<int>(hall_ray_x_.size());
  // Scratch, in floats: the painted row as F4 pixels with the blur's pads,
  // the blur's prefix sums, the row as packed Y, U, V floats.
  const size_t px_floats = 4 * static_cast<size_t>(w + 2 * pad) + 4;
  const size_t prefix_floats = blurred ? 4 * static_cast<size_t>(blur.n + 1) : 0;
  const size_t row_floats = 3 * static_cast<size_t>(w) + 4;
  std::vector<float> scratch(px_floats + prefix_floats + row_floats);
  float* px = scratch.data();
  float* prefix = px + px_floats;
  float* col = prefix + prefix_floats;
  std::vector<double> az(static_cast<size_t>(samples)), el(static_cast<size_t>(samples));
  // Painted pixels go to `paint` every `stride` floats: F4 pixels for the
  // blur, else packed straight into `col` (each store's fourth float is
  // overwritten by the next pixel's; the last one lands in the slack).
  float* const paint = blurred ? px + 4 * pad : col;
  const int stride = blurred ? 4 : 3;

  YuvFrame frame;
  frame.width = w;
  frame.height = h;
  frame.yuv.resize(3 * n);
  const bool noisy = def_.noise_sigma > 0.0;
  Fnv1a64 id;
  id.add(static_cast<uint64_t>(RngEntity::kWorldCamera));
  id.add(static_cast<uint64_t>(viewer_wire_id));
  id.add(tick);
  RngStream rng(seed, id.value());

  for (int j = 0; j < h; ++j) {
    const uint8_t* row_keys = keys.data() + static_cast<size_t>(j) * w;
    const double ray_y = (j + 0.5 - h / 2.0) / pinhole_.fy;
    bool sampled = false;  // the row's hall samples, made at its first hall pixel
    auto sample_row = [&] {
      for (int q = 0; q < samples; ++q) {
        const double ray_x = hall_ray_x_[static_cast<size_t>(q)];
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
    // The row in runs of one key: a constant colour, the hall or the shaded ball.
    for (int i = 0; i < w;) {
      const uint8_t key = row_keys[i];
      const int end = run_end(row_keys, i, w);
      const uint8_t object = key_object(key);
      if (object == object_id::kNone) {
        if (!sampled) sample_row();
        auto az_at = [&](int x) {
          const int q = x / kHallStep;
          const double t = static_cast<double>(x % kHallStep) / kHallStep;
          return azimuth_block(az[q] + t * (az[q + 1] - az[q]));
        };
        auto el_at = [&](int x) {
          const int q = x / kHallStep;
          const double t = static_cast<double>(x % kHallStep) / kHallStep;
          return elevation_block(el[q] + t * (el[q + 1] - el[q]));
        };
        // Within one sample interval the interpolated azimuth and elevation
        // are monotonic in the column, and so are their blocks: where the
        // interval's first and last pixels of the run share a block, so do
        // the pixels between.
        while (i < end) {
          const int last = std::min(end, (i / kHallStep + 1) * kHallStep) - 1;
          const int a0 = az_at(i), a1 = az_at(last), e0 = el_at(i), e1 = el_at(last);
          for (int x = i; x <= last; ++x) {
            const bool inner = x != i && x != last;
            const int a = inner ? (a0 == a1 ? a0 : az_at(x)) : (x == i ? a0 : a1);
            const int e = inner ? (e0 == e1 ? e0 : el_at(x)) : (x == i ? e0 : e1);
            store4(paint + stride * x, load4(hall_[static_cast<size_t>(a) * kHallElevationBins + e].data()));
          }
          i = last + 1;
        }
      } else if (shade_ball && object == object_id::kBall) {
        const Yuv c = key_colour_[key];
        for (; i < end; ++i) {
          const double dx = (i + 0.5 - ball_u) * inv_ru, dy = (j + 0.5 - ball_v) * inv_rv;
          const double r2 = std::min(1.0, dx * dx + dy * dy);
          const float sh = static_cast<float>(1.0 - 0.30 * r2 - 0.20 * std::max(0.0, dy));
          const F4 v = {c.y * sh, 128.0f + (c.u - 128.0f) * sh, 128.0f + (c.v - 128.0f) * sh, 0.0f};
          store4(paint + stride * i, v);
        }
      } else {
        const Yuv c = key_colour_[key];
        const F4 v = {c.y, c.u, c.v, 0.0f};
        if (stride == 3) {  // four packed pixels as three stores
          const F4 v0 = {c.y, c.u, c.v, c.y}, v1 = {c.u, c.v, c.y, c.u}, v2 = {c.v, c.y, c.u, c.v};
          for (; i + 4 <= end; i += 4) {
            store4(paint + 3 * i, v0);
            store4(paint + 3 * i + 4, v1);
            store4(paint + 3 * i + 8, v2);
          }
        }
        for (; i < end; ++i) store4(paint + stride * i, v);
      }
    }
    if (blurred) blur.apply(px, prefix, col);
    uint8_t* const out = frame.yuv.data() + 3 * static_cast<size_t>(j) * w;
    if (noisy) {
      static_assert(kNoiseTableSize == 4096, "quantize_noisy draws 12-bit indices");
      quantize_noisy(col, w, noise_.data(), &rng, out);
    } else {
      quantize(col, 3 * w, out);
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
