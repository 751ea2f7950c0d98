#include "launch/fault_schedule.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "common/core/rng.h"

namespace legged::launch {

const std::vector<std::string>& match_process_names() {
  static const std::vector<std::string> kNames{"worldsim", "referee", "red-1",  "red-2",
                                               "red-3",    "blue-1",  "blue-2", "blue-3"};
  return kNames;
}

bool is_match_process(const std::string& name) {
  const auto& names = match_process_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

const char* fault_kind_name(FaultKind k) { return k == FaultKind::kKill ? "kill" : "freeze"; }

namespace {

// The whole of `text` as a decimal integer in [lo, hi]; no sign, no spaces.
template <typename Int>
bool parse_int(const std::string& text, Int lo, Int hi, Int* out) {
  if (text.empty() || text[0] < '0' || text[0] > '9') return false;
  Int v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi) return false;
  *out = v;
  return true;
}

Status bad(const char* flag, const std::string& value, const std::string& what) {
  return Status::Error(std::string(flag) + ": " + value + ": " + what);
}

// NAME@REST: checks NAME, returns REST.
Expected<std::string> split_target(const char* flag, const std::string& value, const char* form, std::string* name) {
  const size_t at = value.find('@');
  if (at == std::string::npos) return bad(flag, value, std::string("expected ") + form);
  *name = value.substr(0, at);
  if (!is_match_process(*name)) {
    return bad(flag, value,
               "unknown process '" + *name + "' (worldsim, referee, red-1..red-3, blue-1..blue-3)");
  }
  return value.substr(at + 1);
}

Expected<int64_t> parse_tick(const char* flag, const std::string& value, const std::string& text) {
  int64_t tick = 0;
  if (!parse_int<int64_t>(text, 0, kMaxFaultTick, &tick)) {
    return bad(flag, value, "TICK '" + text + "' must be a whole number 0.." + std::to_string(kMaxFaultTick));
  }
  return tick;
}

}  // namespace

Expected<Fault> parse_kill(const std::string& value) {
  Fault f;
  f.kind = FaultKind::kKill;
  f.origin = "--kill";
  auto rest = split_target("--kill", value, "NAME@TICK, e.g. blue-2@1500", &f.process);
  if (!rest) return rest.status();
  auto tick = parse_tick("--kill", value, *rest);
  if (!tick) return tick.status();
  f.tick = *tick;
  return f;
}

Expected<Fault> parse_freeze(const std::string& value) {
  Fault f;
  f.kind = FaultKind::kFreeze;
  f.origin = "--freeze";
  auto rest = split_target("--freeze", value, "NAME@TICK:MS, e.g. red-1@500:3000", &f.process);
  if (!rest) return rest.status();
  const size_t colon = rest->find(':');
  if (colon == std::string::npos) return bad("--freeze", value, "expected NAME@TICK:MS, e.g. red-1@500:3000");
  auto tick = parse_tick("--freeze", value, rest->substr(0, colon));
  if (!tick) return tick.status();
  f.tick = *tick;
  const std::string ms = rest->substr(colon + 1);
  if (!parse_int<int>(ms, 1, kMaxFreezeMs, &f.freeze_ms)) {
    return bad("--freeze", value, "MS '" + ms + "' must be a whole number of milliseconds 1.." +
                                      std::to_string(kMaxFreezeMs));
  }
  return f;
}

Expected<ChaosSpec> parse_chaos(const std::string& value) {
  ChaosSpec c;
  const size_t colon = value.find(':');
  const std::string seed = value.substr(0, colon);
  if (!parse_int<uint64_t>(seed, 0, UINT64_MAX, &c.seed)) {
    return bad("--chaos", value, "SEED '" + seed + "' must be a whole number (SEED[:N])");
  }
  if (colon != std::string::npos) {
    const std::string n = value.substr(colon + 1);
    if (!parse_int<int>(n, 1, kMaxChaosKills, &c.kills)) {
      return bad("--chaos", value, "N '" + n + "' must be a number of kills 1.." + std::to_string(kMaxChaosKills));
    }
  }
  return c;
}

int64_t match_span_ticks(double half_s) {
  return std::max<int64_t>(1, static_cast<int64_t>(std::llround(2.0 * half_s * 25.0)));
}

std::vector<Fault> draw_chaos(const ChaosSpec& chaos, int64_t span_ticks) {
  RngStream rng(chaos.seed, kChaosStream);
  const int64_t lo = std::max<int64_t>(1, span_ticks / 20);
  const int64_t hi = std::max<int64_t>(lo, span_ticks * 19 / 20);
  const auto& names = match_process_names();
  std::vector<Fault> out;
  for (int i = 0; i < chaos.kills; ++i) {
    Fault f;
    f.kind = FaultKind::kKill;
    f.origin = "--chaos";
    f.process = names[rng.below(names.size())];
    f.tick = lo + static_cast<int64_t>(rng.below(static_cast<uint64_t>(hi - lo + 1)));
    out.push_back(f);
  }
  std::stable_sort(out.begin(), out.end(), [](const Fault& a, const Fault& b) { return a.tick < b.tick; });
  return out;
}

Expected<std::vector<Fault>> fault_schedule(const std::vector<std::string>& kills,
                                            const std::vector<std::string>& freezes, const std::string& chaos,
                                            double half_s) {
  std::vector<Fault> all;
  for (const std::string& k : kills) {
    auto f = parse_kill(k);
    if (!f) return f.status();
    all.push_back(*f);
  }
  for (const std::string& z : freezes) {
    auto f = parse_freeze(z);
    if (!f) return f.status();
    all.push_back(*f);
  }
  if (!chaos.empty()) {
    auto c = parse_chaos(chaos);
    if (!c) return c.status();
    for (const Fault& f : draw_chaos(*c, match_span_ticks(half_s))) all.push_back(f);
  }
  std::stable_sort(all.begin(), all.end(), [](const Fault& a, const Fault& b) { return a.tick < b.tick; });
  return all;
}

}  // namespace legged::launch
