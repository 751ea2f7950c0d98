// Faults on demand for `legged match`: which process of
// a match to kill or freeze, and at which tick. Pure: parsing, checking and
// the seeded chaos draw; launch/supervisor.h fires them.
//
// Process names (match_process_names()): worldsim, referee, red-1 .. red-3,
// blue-1 .. blue-3 (never the launcher).
//
//   --kill NAME@TICK        SIGKILL when the launcher's latest GameState tick
//                           reaches TICK
//   --freeze NAME@TICK:MS   SIGSTOP at TICK, SIGCONT MS wall milliseconds later
//   --chaos SEED[:N]        N kills (default 1, at most kMaxChaosKills): each
//                           process uniform over the eight, each tick uniform in
//                           the middle 90 % of the match's span (chaos_ticks),
//                           drawn from RngStream(SEED, kChaosStream); the same
//                           SEED, N and span always give the same schedule
//
// A parse error is a Status "--kill: <value>: <what>" (the flag named), which
// the launcher reports as bad input (exit 2).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/core/status.h"

namespace legged::launch {

enum class FaultKind { kKill, kFreeze };

struct Fault {
  FaultKind kind = FaultKind::kKill;
  std::string process;  // one of match_process_names()
  int64_t tick = 0;     // fires once the GameState tick seen is >= tick
  int freeze_ms = 0;    // kFreeze: wall milliseconds between SIGSTOP and SIGCONT
  std::string origin;   // "--kill", "--freeze" or "--chaos"

  bool operator==(const Fault& o) const {
    return kind == o.kind && process == o.process && tick == o.tick && freeze_ms == o.freeze_ms && origin == o.origin;
  }
};

struct ChaosSpec {
  uint64_t seed = 0;
  int kills = 1;
};

constexpr int kMaxChaosKills = 64;
constexpr int64_t kMaxFaultTick = 100'000'000;
constexpr int kMaxFreezeMs = 600'000;
constexpr uint64_t kChaosStream = 0xC4A05;

// "worldsim", "referee", "red-1", ..., "blue-3".
const std::vector<std::string>& match_process_names();
bool is_match_process(const std::string& name);

const char* fault_kind_name(FaultKind k);  // "kill" | "freeze"

Expected<Fault> parse_kill(const std::string& value);     // NAME@TICK
Expected<Fault> parse_freeze(const std::string& value);   // NAME@TICK:MS
Expected<ChaosSpec> parse_chaos(const std::string& value);  // SEED[:N]

// The ticks a match of two halves of half_s simulated seconds plays at
// least (25 ticks a second; kick-offs and half time add more).
int64_t match_span_ticks(double half_s);

// The chaos kills for a span of `span_ticks`, sorted by tick (ties keep
// their draw order); ticks in [span/20, span*19/20], at least 1.
std::vector<Fault> draw_chaos(const ChaosSpec& chaos, int64_t span_ticks);

// All the faults of a match, sorted by tick (stable): --kill and --freeze
// values parsed, plus the chaos draw when `chaos` is not empty. The first
// bad value is the error.
Expected<std::vector<Fault>> fault_schedule(const std::vector<std::string>& kills,
                                            const std::vector<std::string>& freezes, const std::string& chaos,
                                            double half_s);

}  // namespace legged::launch
