// The referee's tick gate (referee --gated): a driver outside the lockstep
// (`legged scenario`) decides at which tick its commands take effect.
//
// Protocol, on the RefereeCommand / RefereeEvent topics:
//   - RefereeCommand verb kGateVerb ("gate"), args {T}: the referee may
//     decide every tick up to and including T. Grants only grow; a smaller
//     T is a repeat. Gate commands never reach the rules core.
//   - When the referee has decided tick T (the newest granted), it writes a
//     RefereeEvent of type RefereeEventType::kHeld ("held"), tick T, under the gate
//     command's id, after every event and answer of tick T: a reader that
//     has the marker holds every event of ticks <= T (one writer, reliable,
//     in order). A gate for a tick already decided is answered at once, so
//     a driver may resend a gate it got no marker for (a restarted referee).
//   - Operator commands that arrive before a gate for T+1 are applied at
//     tick T+1, so a driver that sends them before that gate fixes their
//     tick, and a gated match is a deterministic function of its seed and
//     the driver's commands.
// Not gated (the default), every call is a no-op and nothing is held.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/core/referee_event_type.h"
#include "referee.h"

namespace legged::referee {

inline constexpr const char* kGateVerb = "gate";

class TickGate {
 public:
  explicit TickGate(bool enabled) : enabled_(enabled) {}

  // True when `c` is a gate command (consumed here; a malformed one is
  // ignored). `decided` is the newest tick decided so far (-1: none).
  bool take(const legged::msg::RefereeCommand& c, int64_t decided) {
    if (!enabled_ || c.verb().to_string() != kGateVerb) return false;
    if (c.args().size() != 1) return true;
    char* end = nullptr;
    const long long t = std::strtoll(c.args()[0].c_str(), &end, 10);
    if (end == c.args()[0].c_str() || *end != '\0') return true;
    if (t > allowed_) {
      allowed_ = t;
      id_ = c.command_id().to_string();
    }
    if (t <= decided) due_.push_back(marker(c.command_id().to_string(), t));
    return true;
  }

  // Whether tick `t` may be decided now.
  bool may_decide(int64_t t) const { return !enabled_ || t <= allowed_; }
  // Whether a truth is waiting for a grant (the caller then waits for commands).
  bool holding(int64_t next_tick) const { return enabled_ && next_tick > allowed_; }

  // Call after deciding tick `t`; the markers to write now, in order.
  std::vector<legged::msg::RefereeEvent> after(int64_t t) {
    if (enabled_ && t == allowed_) due_.push_back(marker(id_, t));
    std::vector<legged::msg::RefereeEvent> out;
    out.swap(due_);
    return out;
  }
  // Markers owed without a decision (gates for ticks already decided).
  std::vector<legged::msg::RefereeEvent> pending() {
    std::vector<legged::msg::RefereeEvent> out;
    out.swap(due_);
    return out;
  }

 private:
  static legged::msg::RefereeEvent marker(const std::string& id, int64_t t) {
    legged::msg::RefereeEvent e;
    e.command_id(id.substr(0, 64));
    e.tick(static_cast<int32_t>(t));
    e.type(referee_event_type_name(RefereeEventType::kHeld));
    e.accepted(true);
    e.detail("held after tick " + std::to_string(t));
    return e;
  }

  bool enabled_ = false;
  int64_t allowed_ = -1;
  std::string id_;
  std::vector<legged::msg::RefereeEvent> due_;
};

}  // namespace legged::referee
