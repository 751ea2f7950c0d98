// A walk profile (configs/walks/<name>.yaml): the PWalk stance and step
// timing a team walks with, in place of the appendix's table defaults for
// one walk type. `legged walk-optimise --out FILE` writes them; a team
// config uses one with the key walk.profile (docs/locomotion.md).
//
// REQUIRES: a YAML file with walk_type (0 fast trot, 1 trot), pg and the
//           eight stance keys of the appendix (hf_mm, hb_mm, hdf_mm,
//           hdb_mm, ffo_mm, fso_mm, bfo_mm, bso_mm); optional
//           max_forward_m_per_step (the stride the profile was found
//           with) and odometry (calibration keys, see robot_model.h) for
//           this stance.
// PROVIDES: WalkProfile::load(): the values, range-checked as PWalk's
//           validate() checks them, or `<file>:<line>: <key>: <what>`;
//           walk_profile_yaml(): the file text for a profile (what load()
//           reads back).
#pragma once

#include <optional>
#include <string>

#include "common/config/robot_model.h"
#include "common/core/status.h"
#include "common/core/walk_type.h"

namespace legged {

struct WalkProfile {
  std::string name;  // file stem
  WalkType walk_type = WalkType::kFastTrot;  // a gait: key walk_type, 0 fast trot or 1 trot
  int pg = 65;
  double hf_mm = 0.0, hb_mm = 0.0, hdf_mm = 0.0, hdb_mm = 0.0;
  double ffo_mm = 0.0, fso_mm = 0.0, bfo_mm = 0.0, bso_mm = 0.0;
  std::optional<double> max_forward_m_per_step;
  std::optional<OdometryCalibration> odometry;

  static Expected<WalkProfile> load(const std::string& path);
};

// YAML text of p, with `comment` (may hold several lines) as a header.
std::string walk_profile_yaml(const WalkProfile& p, const std::string& comment);

}  // namespace legged
