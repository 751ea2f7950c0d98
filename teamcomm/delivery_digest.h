// A running fingerprint of what teamcomm handed a robot's brain: for every
// cycle the tick and each delivered report (sender, tick, every field), so
// two runs of the same seed can be compared report for report (the
// determinism rule of docs/teamcomm.md). FNV-1a, 64 bit, over the exact
// bit patterns. Pure.
//
// Checkpoints: the value after the cycle of every tick that is a multiple
// of kCheckpointTicks, so two runs can be compared over the ticks both
// cycled even if one skipped the very last frame of the match (a robot
// stops at the final whistle, possibly with a frame not yet run).
//
// REQUIRES: the reports in the order deliver() gives them, ticks rising.
// PROVIDES: add(tick, reports); value() / hex(); reports() counted;
//           checkpoints() tick -> value.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "teamcomm/team_report.h"

namespace legged::teamcomm {

class DeliveryDigest {
 public:
  void add(int64_t tick, const std::vector<TeamReport>& delivered);
  static constexpr int64_t kCheckpointTicks = 100;

  uint64_t value() const { return hash_; }
  std::string hex() const;
  int64_t reports() const { return reports_; }
  const std::map<int64_t, uint64_t>& checkpoints() const { return checkpoints_; }
  static std::string hex(uint64_t v);

 private:
  void mix(uint64_t v);
  void mix(double v);

  uint64_t hash_ = 14695981039346656037ull;
  int64_t reports_ = 0;
  std::map<int64_t, uint64_t> checkpoints_;
};

}  // namespace legged::teamcomm
