// The referee's journal (common/journal): everything that decides the game,
// so that a referee started again with --resume rebuilds exactly the state
// of the one that died by running the same core over the same inputs.
//
// Records:
//   kHeader (first): the match it belongs to (teams, half, seed, camera,
//     manual start, the rules file's text); a resume of another match is
//     refused.
//   kTick (one per decided tick, in tick order): the WorldTruth the tick was
//     decided on, every field as received, and the operator orders applied
//     at that step (id, verb, args, reason), in order.
// A tick record is flushed before any output of that tick is published
// (write-ahead): whatever the world, the robots or an operator saw of a
// decision is in the journal.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/core/status.h"
#include "referee/rules/referee_core.h"
#include "world.h"

namespace legged::referee {

enum class JournalRecordType : uint8_t { kHeader = 1, kTick = 2 };

struct JournalHeader {
  std::string home;
  std::string away;
  double half_s = 0.0;
  uint64_t seed = 0;
  std::string camera;
  bool manual = false;
  std::string rules_text;

  bool operator==(const JournalHeader& o) const {
    return home == o.home && away == o.away && half_s == o.half_s && seed == o.seed && camera == o.camera &&
           manual == o.manual && rules_text == o.rules_text;
  }
  // "seed 3, not 4"-style description of the first difference from `o`.
  std::string difference_from(const JournalHeader& o) const;
};

struct JournalTick {
  legged::msg::WorldTruth truth;
  std::vector<RefereeOrder> orders;
};

std::string encode_header(const JournalHeader& h);
Expected<JournalHeader> decode_header(const std::string& payload);
std::string encode_tick(const legged::msg::WorldTruth& truth, const std::vector<RefereeOrder>& orders);
Expected<JournalTick> decode_tick(const std::string& payload);

}  // namespace legged::referee
