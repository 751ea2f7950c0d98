#include "robot/motion/pwalk/para_walk_params.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace legged::robot::pwalk {
namespace {

std::string format_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

Status field_error(const char* field, double value, const std::string& what) {
  return Status::Error(std::string(field) + ": " + format_number(value) + " " + what);
}

// Checks value is finite and inside [lo, hi]; writes the first failure.
bool check_range(Status* out, const char* field, double value, double lo, double hi) {
  if (!std::isfinite(value)) {
    *out = field_error(field, value, "is not finite");
    return false;
  }
  if (value < lo || value > hi) {
    *out = field_error(field, value, "is outside [" + format_number(lo) + ", " + format_number(hi) + "]");
    return false;
  }
  return true;
}

bool check_finite(Status* out, const char* field, double value) {
  if (std::isfinite(value)) return true;
  *out = field_error(field, value, "is not finite");
  return false;
}

bool check_positive(Status* out, const char* field, double value, double hi) {
  if (!check_finite(out, field, value)) return false;
  if (value <= 0.0) {
    *out = field_error(field, value, "must be > 0");
    return false;
  }
  return check_range(out, field, value, 0.0, hi);
}

}  // namespace

ParaWalkParams default_params(WalkType walk_type) {
  ParaWalkParams p;  // trot table
  if (walk_type == WalkType::kFastTrot) {
    p.pg = 65;
    p.hf_mm = 73.0;
    p.hb_mm = 97.0;
    p.hdf_mm = 16.0;
    p.hdb_mm = 19.0;
    p.ffo_mm = 33.0;
    p.fso_mm = 20.0;
    p.bfo_mm = -35.0;
    p.bso_mm = 20.0;
  }
  p.walk_type = walk_type;
  return p;
}

ParaWalkParams make_para_walk(double forward_cm, double left_cm, double turn_ccw_deg) {
  ParaWalkParams p = default_params(WalkType::kTrot);
  p.forward_cm = forward_cm;
  p.left_cm = left_cm;
  p.turn_ccw_deg = turn_ccw_deg;
  return p;
}

ParaWalkParams make_para_head(int head_type, double tilt_deg, double pan_deg) {
  ParaWalkParams p = default_params(WalkType::kHeadOnly);
  p.head_type = head_type;
  p.tilt_deg = tilt_deg;
  p.pan_deg = pan_deg;
  return p;
}

ParaWalkParams make_para_walk(WalkType walk_type, double forward_cm, double left_cm, double turn_ccw_deg, double hf_mm,
                              double hb_mm, double hdf_mm, double hdb_mm, double ffo_mm, double fso_mm, double bfo_mm,
                              double bso_mm) {
  const ParaWalkParams table = default_params(walk_type);
  return make_para_walk(walk_type, forward_cm, left_cm, turn_ccw_deg, table.pg, hf_mm, hb_mm, hdf_mm, hdb_mm, ffo_mm,
                        fso_mm, bfo_mm, bso_mm, kHeadNone, 0.0, 0.0, 0.0);
}

ParaWalkParams make_para_walk(WalkType walk_type, double forward_cm, double left_cm, double turn_ccw_deg, int pg,
                              double hf_mm, double hb_mm, double hdf_mm, double hdb_mm, double ffo_mm, double fso_mm,
                              double bfo_mm, double bso_mm, int head_type, double tilt_deg, double pan_deg,
                              double mouth_deg) {
  ParaWalkParams p;
  p.walk_type = walk_type;
  p.forward_cm = forward_cm;
  p.left_cm = left_cm;
  p.turn_ccw_deg = turn_ccw_deg;
  p.pg = pg;
  p.hf_mm = hf_mm;
  p.hb_mm = hb_mm;
  p.hdf_mm = hdf_mm;
  p.hdb_mm = hdb_mm;
  p.ffo_mm = ffo_mm;
  p.fso_mm = fso_mm;
  p.bfo_mm = bfo_mm;
  p.bso_mm = bso_mm;
  p.head_type = head_type;
  p.tilt_deg = tilt_deg;
  p.pan_deg = pan_deg;
  p.mouth_deg = mouth_deg;
  return p;
}

Status validate(const ParaWalkParams& p) {
  if (!walk_type_from_octet(walk_type_octet(p.walk_type))) {
    return field_error("walk_type", walk_type_octet(p.walk_type), "is not 0, 1, 2 or 255");
  }
  Status s;
  const bool walking = is_gait(p.walk_type);
  if (walking) {
    if (!check_range(&s, "forward_cm", p.forward_cm, -10.0, 10.0)) return s;
    if (!check_range(&s, "left_cm", p.left_cm, -8.0, 8.0)) return s;
    if (!check_range(&s, "turn_ccw_deg", p.turn_ccw_deg, -60.0, 60.0)) return s;
    if (p.pg <= 0 || p.pg % 5 != 0) return field_error("pg", p.pg, "is not a positive multiple of 5");
    if (p.pg > 500) return field_error("pg", p.pg, "is more than 500 (a 4 s step)");
    if (!check_range(&s, "hf_mm", p.hf_mm, 30.0, 130.0)) return s;
    if (!check_range(&s, "hb_mm", p.hb_mm, 30.0, 140.0)) return s;
    if (!check_positive(&s, "hdf_mm", p.hdf_mm, 50.0)) return s;
    if (!check_positive(&s, "hdb_mm", p.hdb_mm, 50.0)) return s;
    if (!check_range(&s, "ffo_mm", p.ffo_mm, -80.0, 80.0)) return s;
    if (!check_range(&s, "fso_mm", p.fso_mm, -30.0, 80.0)) return s;
    if (!check_range(&s, "bfo_mm", p.bfo_mm, -80.0, 80.0)) return s;
    if (!check_range(&s, "bso_mm", p.bso_mm, -30.0, 80.0)) return s;
  } else {
    // Ignored by the kick and head-only types, but never let a NaN in.
    if (!check_finite(&s, "forward_cm", p.forward_cm)) return s;
    if (!check_finite(&s, "left_cm", p.left_cm)) return s;
    if (!check_finite(&s, "turn_ccw_deg", p.turn_ccw_deg)) return s;
    if (!check_finite(&s, "hf_mm", p.hf_mm)) return s;
    if (!check_finite(&s, "hb_mm", p.hb_mm)) return s;
    if (!check_finite(&s, "hdf_mm", p.hdf_mm)) return s;
    if (!check_finite(&s, "hdb_mm", p.hdb_mm)) return s;
    if (!check_finite(&s, "ffo_mm", p.ffo_mm)) return s;
    if (!check_finite(&s, "fso_mm", p.fso_mm)) return s;
    if (!check_finite(&s, "bfo_mm", p.bfo_mm)) return s;
    if (!check_finite(&s, "bso_mm", p.bso_mm)) return s;
  }
  if (p.head_type < kHeadNone || p.head_type > kHeadAbsoluteSteps) {
    return field_error("head_type", p.head_type, "is not 0..3");
  }
  if (!check_range(&s, "tilt_deg", p.tilt_deg, -360.0, 360.0)) return s;
  if (!check_range(&s, "pan_deg", p.pan_deg, -360.0, 360.0)) return s;
  if (!check_range(&s, "mouth_deg", p.mouth_deg, -90.0, 90.0)) return s;
  return Status::Ok();
}

}  // namespace legged::robot::pwalk
