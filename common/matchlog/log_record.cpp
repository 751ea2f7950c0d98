#include "common/matchlog/log_record.h"

#include <array>
#include <utility>

namespace legged::matchlog {

namespace {

constexpr std::array<std::pair<RecordKind, const char*>, kRecordKindCount> kNames{{
    {RecordKind::kMeta, "meta"},
    {RecordKind::kTruth, "truth"},
    {RecordKind::kGameState, "game_state"},
    {RecordKind::kEvent, "event"},
    {RecordKind::kRobotStatus, "robot_status"},
}};

}  // namespace

const char* record_kind_name(RecordKind kind) {
  for (const auto& [k, name] : kNames) {
    if (k == kind) return name;
  }
  return "unknown";
}

std::optional<RecordKind> record_kind_from_name(const std::string& name) {
  for (const auto& [k, n] : kNames) {
    if (name == n) return k;
  }
  return std::nullopt;
}

}  // namespace legged::matchlog
