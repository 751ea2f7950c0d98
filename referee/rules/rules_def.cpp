// RulesDef loading: configs/rules/<name>.yaml through the strict reader.
#include <cmath>
#include <sstream>

#include "common/config/config_reader.h"
#include "referee/rules/referee_core.h"

namespace legged::referee {

namespace {

// Longest duration any rules key accepts: a day of simulated time.
constexpr double kMaxDurationS = 86400.0;

Expected<RulesDef> read_rules(Expected<ConfigFile> file) {
  if (!file) return file.status();
  RulesDef r;
  ConfigMap m = file->root();
  m.required("half_s", &r.half_s, Range{0.0, kMaxDurationS})
      .optional("ready_s", &r.ready_s, Range{0.0, kMaxDurationS})
      .optional("set_s", &r.set_s, Range{0.0, kMaxDurationS})
      .optional("half_time_s", &r.half_time_s, Range{0.0, kMaxDurationS})
      .optional("goal_celebration_s", &r.goal_celebration_s, Range{0.0, kMaxDurationS})
      .optional("inactive_after_ticks", &r.inactive_after_ticks, Range{1.0, 1e6})
      .optional("switch_ends_at_half", &r.switch_ends_at_half)
      .optional("auto_start", &r.auto_start)
      .optional("stuck_ball_s", &r.stuck_ball_s, Range{0.0, kMaxDurationS})
      .optional("stuck_ball_progress_m", &r.stuck_ball_progress_m, Range{0.0, 10.0})
      .optional("penalty_s", &r.penalty_s, Range{0.0, kMaxDurationS})
      .optional("illegal_defender", &r.illegal_defender)
      .optional("locked_s", &r.locked_s, Range{0.0, kMaxDurationS})
      .optional("locked_distance_m", &r.locked_distance_m, Range{0.0, 10.0})
      .optional("locked_move_m", &r.locked_move_m, Range{0.0, 10.0})
      .optional("separate_m", &r.separate_m, Range{0.0, 10.0});
  // A half must hold at least one tick; the range above admits 0.
  if (m.has("half_s") && std::isfinite(r.half_s) && ticks_for_s(r.half_s) < 1) {
    std::ostringstream what;
    what << "must be positive (at least one tick of " << kTickS << " s)";
    m.fail("half_s", what.str());
  }
  Status s = m.finish();
  if (!s.ok()) return s;
  return r;
}

}  // namespace

int64_t ticks_for_s(double duration_s) {
  if (!(duration_s > 0.0)) return 0;
  return static_cast<int64_t>(std::llround(duration_s / kTickS));
}

Expected<RulesDef> RulesDef::load(const std::string& path) { return read_rules(ConfigFile::load(path)); }

Expected<RulesDef> RulesDef::parse(const std::string& text, const std::string& name) {
  return read_rules(ConfigFile::parse(text, name));
}

}  // namespace legged::referee
