#include "robot/motion/team_walk_def.h"

#include <array>
#include <filesystem>

#include "common/core/enum_names.h"
#include "common/core/geometry.h"

namespace legged {

const char* walk_motion_name(WalkMotion m) { return m == WalkMotion::kThin ? "thin" : "pwalk"; }

bool parse_walk_motion(const std::string& text, WalkMotion* out) {
  const auto m = enum_from_name(std::array{WalkMotion::kPWalk, WalkMotion::kThin}, walk_motion_name, text);
  if (m) *out = *m;
  return m.has_value();
}

namespace {

// configs/walks/<name>.yaml beside the team's folder, or a file relative to it.
std::filesystem::path profile_path(const std::string& profile, const std::string& team_dir) {
  const bool is_file = profile.find('/') != std::string::npos ||
                       (profile.size() > 5 && profile.compare(profile.size() - 5, 5, ".yaml") == 0);
  const std::filesystem::path dir(team_dir);
  if (!is_file) return (dir / ".." / "walks" / (profile + ".yaml")).lexically_normal();
  const std::filesystem::path file(profile);
  return (file.is_absolute() ? file : dir / file).lexically_normal();
}

}  // namespace

void read_config(ConfigMap section, const std::string& team_dir, TeamWalkDef* def) {
  double turn_deg = rad_to_deg(def->max_turn_rad_per_step);
  int gait = def->walk_type == WalkType::kFastTrot ? 0 : 1;
  section.optional("walk_type", &gait, Range{0, 1})
      .optional("pg", &def->pg, Range{5, 500})
      .optional("max_forward_m_per_step", &def->max_forward_m_per_step, Range{0.0, 0.3})
      .optional("max_left_m_per_step", &def->max_left_m_per_step, Range{0.0, 0.2})
      .optional("max_turn_deg_per_step", &turn_deg, Range{0.0, 90.0});
  def->max_turn_rad_per_step = deg_to_rad(turn_deg);
  def->walk_type = gait == 0 ? WalkType::kFastTrot : WalkType::kTrot;
  if (section.has("profile")) {
    std::string profile;
    section.required("profile", &profile);
    auto loaded = WalkProfile::load(profile_path(profile, team_dir).string());
    if (!loaded) {
      section.fail("profile", "'" + profile + "': " + loaded.status().message());
    } else {
      def->profile = *loaded;
      def->walk_type = loaded->walk_type;
      def->pg = loaded->pg;
      if (loaded->max_forward_m_per_step && !section.has("max_forward_m_per_step")) {
        def->max_forward_m_per_step = *loaded->max_forward_m_per_step;
      }
    }
  }
  optional_choice(section, "motion", parse_walk_motion, &def->motion, "motion", "pwalk or thin");
  if (def->pg % 5 != 0) section.fail("pg", "must be a positive multiple of 5");
}

}  // namespace legged
