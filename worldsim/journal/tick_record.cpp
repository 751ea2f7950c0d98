#include "worldsim/journal/tick_record.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

namespace legged::worldsim {

namespace {

constexpr int kLegValues = kSubstepsPerTick * 12;
constexpr int kFloats = kLegValues + 7;
constexpr int kCodeBytes = (kFloats + 3) / 4;
constexpr int kBytesOfCode[4] = {0, 1, 2, 4};

uint32_t bits_of(float v) {
  uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

float float_of(uint32_t b) {
  float v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

int code_of(uint32_t r) {
  if (r == 0) return 0;
  if (r <= 0xFFu) return 1;
  if (r <= 0xFFFFu) return 2;
  return 3;
}

// The zigzagged difference of the bit patterns (mod 2^32: reversible for
// every pattern, NaNs included), and back.
uint32_t residual_of(float v, float reference) {
  const uint32_t d = bits_of(v) - bits_of(reference);
  return (d << 1) ^ (0u - (d >> 31));
}

float value_of(uint32_t r, float reference) {
  const uint32_t d = (r >> 1) ^ (0u - (r & 1u));
  return float_of(bits_of(reference) + d);
}

// The float fields of a command in packing order.
struct Fields {
  std::array<float*, kFloats> at{};
};

Fields fields_of(WireCommand& c) {
  Fields f;
  int i = 0;
  for (auto& frame : c.leg_rad) {
    for (float& v : frame) f.at[i++] = &v;
  }
  for (float* v : {&c.forward_m_per_step, &c.left_m_per_step, &c.turn_ccw_rad_per_step, &c.step_period_s,
                   &c.head_tilt_rad, &c.head_pan_rad, &c.mouth_rad}) {
    f.at[i++] = v;
  }
  return f;
}

// The reference of field i. A leg joint: the cubic extrapolation of the
// same joint's four frames before (across the previous command), computed
// in double (exact for these products, so no contraction or ordering can
// change it) and rounded to float; the previous frame's value when that is
// not a finite float. Any other value: the previous command's. `current`
// holds fields 0..i-1 already.
float reference(int i, const Fields& previous, const Fields& current) {
  if (i >= kLegValues) return *previous.at[i];
  auto back = [&](int n) -> double {
    const int at = i - 12 * n;
    return at >= 0 ? *current.at[at] : *previous.at[kLegValues + at];
  };
  const double p1 = back(1);
  const double cubic = 4.0 * p1 - 6.0 * back(2) + 4.0 * back(3) - back(4);
  if (!std::isfinite(cubic) || std::fabs(cubic) > std::numeric_limits<float>::max()) return static_cast<float>(p1);
  return static_cast<float>(cubic);
}

void put_control(const ControlInput& c, journal::ByteWriter* w) {
  w->put<uint32_t>(c.seq);
  w->put<int32_t>(c.tick);
  w->put<uint8_t>(static_cast<uint8_t>(c.kind));
  w->put<uint16_t>(c.robot_id);
  w->put<double>(c.x_m);
  w->put<double>(c.y_m);
  w->put<double>(c.heading_rad);
  w->put<uint8_t>(c.active ? 1 : 0);
  w->put<uint32_t>(c.game_revision);
}

bool get_control(journal::ByteReader* r, ControlInput* c) {
  c->seq = r->get<uint32_t>();
  c->tick = r->get<int32_t>();
  const uint8_t kind = r->get<uint8_t>();
  c->robot_id = r->get<uint16_t>();
  c->x_m = r->get<double>();
  c->y_m = r->get<double>();
  c->heading_rad = r->get<double>();
  c->active = r->get<uint8_t>() != 0;
  c->game_revision = r->get<uint32_t>();
  c->kind = static_cast<ControlKind>(kind);
  return !r->failed();
}

uint8_t mask_of(const std::array<bool, kMaxRobots>& flags) {
  uint8_t m = 0;
  for (int id = 0; id < kMaxRobots; ++id) m |= flags[id] ? static_cast<uint8_t>(1u << id) : 0;
  return m;
}

void flags_of(uint8_t mask, std::array<bool, kMaxRobots>* flags) {
  for (int id = 0; id < kMaxRobots; ++id) (*flags)[id] = (mask >> id) & 1u;
}

}  // namespace

void CommandCodec::encode(int wire_id, const WireCommand& command, std::string* out) {
  WireCommand& previous = last_[static_cast<size_t>(wire_id)];
  WireCommand current = command;
  const Fields prev = fields_of(previous), cur = fields_of(current);
  std::array<uint32_t, kFloats> r{};
  std::array<uint8_t, kCodeBytes> codes{};
  for (int i = 0; i < kFloats; ++i) {
    r[i] = residual_of(*cur.at[i], reference(i, prev, cur));
    codes[i / 4] |= static_cast<uint8_t>(code_of(r[i]) << (2 * (i % 4)));
  }
  std::array<char, 1 + kCodeBytes + 4 * kFloats> buffer;
  size_t at = 0;
  buffer[at++] = static_cast<char>(command.walk_type);
  for (uint8_t c : codes) buffer[at++] = static_cast<char>(c);
  for (int i = 0; i < kFloats; ++i) {
    const int n = kBytesOfCode[code_of(r[i])];
    for (int b = 0; b < n; ++b) buffer[at++] = static_cast<char>((r[i] >> (8 * b)) & 0xFFu);
  }
  out->append(buffer.data(), at);
  previous = command;
}

bool CommandCodec::decode(int wire_id, journal::ByteReader* in, WireCommand* command) {
  WireCommand& previous = last_[static_cast<size_t>(wire_id)];
  WireCommand current;
  current.walk_type = in->get<uint8_t>();
  std::array<uint8_t, kCodeBytes> codes{};
  for (uint8_t& c : codes) c = in->get<uint8_t>();
  const Fields prev = fields_of(previous), cur = fields_of(current);
  for (int i = 0; i < kFloats; ++i) {
    const int n = kBytesOfCode[(codes[i / 4] >> (2 * (i % 4))) & 3u];
    uint32_t r = 0;
    for (int b = 0; b < n; ++b) r |= static_cast<uint32_t>(in->get<uint8_t>()) << (8 * b);
    *cur.at[i] = value_of(r, reference(i, prev, cur));
  }
  if (in->failed()) return false;
  previous = current;
  *command = current;
  return true;
}

std::string encode_header(const MatchHeader& h) {
  journal::ByteWriter w;
  w.put<uint32_t>(h.version);
  w.put<uint64_t>(h.seed);
  w.put_string(h.camera_mode);
  w.put<uint8_t>(h.legs ? 1 : 0);
  w.put<int32_t>(h.robots);
  const ImageCameraDef& c = h.image_camera;
  w.put<int32_t>(c.width_px);
  w.put<int32_t>(c.height_px);
  w.put<double>(c.lighting);
  w.put<double>(c.chroma_compression);
  w.put<double>(c.noise_sigma);
  w.put<double>(c.exposure_s);
  w.put<double>(c.max_blur_px);
  w.put<uint8_t>(c.ball_shading ? 1 : 0);
  w.put<uint64_t>(c.hall_seed);
  w.put<double>(c.light_warmth);
  w.put<uint64_t>(h.config_hash);
  return w.take();
}

Expected<MatchHeader> decode_header(const std::string& payload) {
  journal::ByteReader r(payload);
  MatchHeader h;
  h.version = r.get<uint32_t>();
  if (r.failed() || h.version != kJournalFormatVersion) {
    return Status::Error("journal header: format version " + std::to_string(h.version) + ", this worldsim reads " +
                         std::to_string(kJournalFormatVersion));
  }
  h.seed = r.get<uint64_t>();
  h.camera_mode = r.get_string();
  h.legs = r.get<uint8_t>() != 0;
  h.robots = r.get<int32_t>();
  ImageCameraDef& c = h.image_camera;
  c.width_px = r.get<int32_t>();
  c.height_px = r.get<int32_t>();
  c.lighting = r.get<double>();
  c.chroma_compression = r.get<double>();
  c.noise_sigma = r.get<double>();
  c.exposure_s = r.get<double>();
  c.max_blur_px = r.get<double>();
  c.ball_shading = r.get<uint8_t>() != 0;
  c.hall_seed = r.get<uint64_t>();
  c.light_warmth = r.get<double>();
  h.config_hash = r.get<uint64_t>();
  if (r.failed() || !r.at_end()) return Status::Error("journal header: malformed");
  return h;
}

std::string header_mismatch(const MatchHeader& j, const MatchHeader& run) {
  std::ostringstream out;
  out.precision(17);
  auto differ = [&](const char* what, const auto& a, const auto& b) {
    if (a == b || !out.str().empty()) return;
    out << what << " " << a << " in the journal, " << b << " here";
  };
  differ("seed", j.seed, run.seed);
  differ("--camera", j.camera_mode, run.camera_mode);
  differ("--legs", j.legs ? "on" : "off", run.legs ? "on" : "off");
  differ("--robots", j.robots, run.robots);
  differ("camera width_px", j.image_camera.width_px, run.image_camera.width_px);
  differ("camera height_px", j.image_camera.height_px, run.image_camera.height_px);
  differ("--lighting", j.image_camera.lighting, run.image_camera.lighting);
  differ("camera chroma_compression", j.image_camera.chroma_compression, run.image_camera.chroma_compression);
  differ("--image-noise", j.image_camera.noise_sigma, run.image_camera.noise_sigma);
  differ("camera exposure_s", j.image_camera.exposure_s, run.image_camera.exposure_s);
  differ("camera max_blur_px", j.image_camera.max_blur_px, run.image_camera.max_blur_px);
  differ("camera ball_shading", j.image_camera.ball_shading, run.image_camera.ball_shading);
  differ("camera hall_seed", j.image_camera.hall_seed, run.image_camera.hall_seed);
  differ("camera light_warmth", j.image_camera.light_warmth, run.image_camera.light_warmth);
  if (out.str().empty() && j.config_hash != run.config_hash) {
    out << "field.yaml/robot.yaml differ from the journal's (config hash " << std::hex << j.config_hash
        << " in the journal, " << run.config_hash << " here)";
  }
  return out.str();
}

std::string encode_tick(const TickInputs& in, CommandCodec* codec) {
  journal::ByteWriter w;
  w.put<int32_t>(static_cast<int32_t>(in.tick));
  w.put<uint8_t>(0);
  std::array<bool, kMaxRobots> has{};
  for (int id = 0; id < kMaxRobots; ++id) has[id] = in.commands[id].has_value();
  w.put<uint8_t>(mask_of(has));
  const Presence& p = in.presence;
  w.put<uint8_t>(mask_of(p.answered));
  w.put<uint8_t>(mask_of(p.absent));
  std::array<bool, kMaxRobots> missing{};
  for (int id = 0; id < kMaxRobots; ++id) missing[id] = p.misses[id] > 0;
  w.put<uint8_t>(mask_of(missing));
  for (int id = 0; id < kMaxRobots; ++id) {
    if (missing[id]) w.put<uint32_t>(p.misses[id]);
  }
  w.put<uint16_t>(static_cast<uint16_t>(in.controls.size()));
  for (const ControlInput& c : in.controls) put_control(c, &w);
  std::string out = w.take();
  out.reserve(out.size() + kMaxRobots * (1 + kCodeBytes + 4 * kFloats));
  for (int id = 0; id < kMaxRobots; ++id) {
    if (has[id]) codec->encode(id, *in.commands[id], &out);
  }
  return out;
}

Status decode_tick(const std::string& payload, CommandCodec* codec, TickInputs* out) {
  journal::ByteReader r(payload);
  TickInputs in;
  in.tick = r.get<int32_t>();
  const uint8_t flags = r.get<uint8_t>();
  std::array<bool, kMaxRobots> has{}, missing{};
  flags_of(r.get<uint8_t>(), &has);
  flags_of(r.get<uint8_t>(), &in.presence.answered);
  flags_of(r.get<uint8_t>(), &in.presence.absent);
  flags_of(r.get<uint8_t>(), &missing);
  for (int id = 0; id < kMaxRobots; ++id) in.presence.misses[id] = missing[id] ? r.get<uint32_t>() : 0;
  const uint16_t controls = r.get<uint16_t>();
  if (r.failed() || flags != 0) return Status::Error("tick record: malformed head");
  in.controls.resize(controls);
  for (ControlInput& c : in.controls) {
    if (!get_control(&r, &c)) return Status::Error("tick record " + std::to_string(in.tick) + ": malformed control");
  }
  for (int id = 0; id < kMaxRobots; ++id) {
    if (!has[id]) continue;
    WireCommand c;
    if (!codec->decode(id, &r, &c)) {
      return Status::Error("tick record " + std::to_string(in.tick) + ": malformed command");
    }
    in.commands[id] = c;
  }
  if (!r.at_end()) return Status::Error("tick record " + std::to_string(in.tick) + ": bytes after its end");
  *out = std::move(in);
  return Status::Ok();
}

}  // namespace legged::worldsim
