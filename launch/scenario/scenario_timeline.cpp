#include "launch/scenario/scenario_timeline.h"

#include <algorithm>

namespace legged::launch::scenario {

Timeline::Timeline(const Scenario& scenario) : scenario_(scenario) {
  done_ = scenario_.steps.empty();
}

std::string Timeline::step_name(size_t i) const {
  const Step& s = scenario_.steps[i];
  return s.name.empty() ? "step " + std::to_string(i + 1) : s.name;
}

void Timeline::fail(int line, int64_t tick, const std::string& message) {
  if (!failure_) failure_ = Failure{line, tick, step_name(index_), message};
}

int64_t Timeline::next_hold() const {
  if (finished()) return start_tick_;
  if (in_span_) return span_to_;
  const Step& s = scenario_.steps[index_];
  switch (s.trigger) {
    case TriggerKind::kNow:
      return earliest_;
    case TriggerKind::kAtTick:
      return std::max(earliest_, s.ticks);
    case TriggerKind::kAfterTicks:
      return earliest_ + s.ticks;
    case TriggerKind::kWhen:
      return earliest_;
  }
  return earliest_;
}

bool Timeline::needs_every_tick() const {
  if (finished()) return false;
  return in_span_ || scenario_.steps[index_].trigger == TriggerKind::kWhen;
}

void Timeline::advance(int64_t tick, bool sent_actions) {
  ++index_;
  in_span_ = false;
  start_tick_ = tick;
  earliest_ = tick + (sent_actions ? 1 : 0);
  if (index_ >= scenario_.steps.size()) done_ = true;
}

std::vector<Action> Timeline::at(const Snapshot& snap) {
  std::vector<Action> out;
  const int64_t t = snap.tick;
  while (!finished()) {
    const Step& s = scenario_.steps[index_];
    if (in_span_) {
      for (const SeenEvent& e : *snap.events) {
        if (e.tick <= span_from_ || e.tick > std::min(t, span_to_)) continue;
        for (const EventMatcher& m : s.never) {
          if (event_matches(m, e)) {
            fail(s.line, e.tick,
                 "expected no " + describe(m) + " until tick " + std::to_string(span_to_) + ", seen " + referee_event_type_name(e.type) +
                     " at tick " + std::to_string(e.tick) + ": " + e.detail);
            return out;
          }
        }
      }
      if (t < span_to_) return out;
      advance(t, false);
      continue;
    }
    if (t < next_hold()) return out;
    if (s.trigger == TriggerKind::kWhen) {
      bool all = true;
      Verdict first_false;
      for (const Condition& c : s.when) {
        const Verdict v = evaluate(c, snap, start_tick_);
        if (!v.ok && all) first_false = v;
        all = all && v.ok;
      }
      if (!all) {
        if (t >= start_tick_ + s.timeout_ticks) {
          fail(s.line, t,
               "timed out after " + std::to_string(s.timeout_ticks) + " ticks waiting for " + first_false.expected +
                   ", seen " + first_false.seen);
        }
        return out;
      }
    }
    for (const Condition& c : s.expect) {
      const Verdict v = evaluate(c, snap, start_tick_);
      if (!v.ok) {
        fail(c.line, t, "expected " + v.expected + ", seen " + v.seen);
        return out;
      }
    }
    out.insert(out.end(), s.actions.begin(), s.actions.end());
    if (!s.never.empty()) {
      in_span_ = true;
      span_from_ = t;
      span_to_ = t + s.span_ticks;
      start_tick_ = t;
      if (s.span_ticks > 0) return out;
      continue;
    }
    advance(t, !s.actions.empty());
  }
  return out;
}

Failure Timeline::waiting(int64_t tick) const {
  Failure f;
  f.tick = tick;
  if (index_ >= scenario_.steps.size()) {
    f.step = "end";
    f.message = "the scenario ended its steps but the match did not end";
    return f;
  }
  const Step& s = scenario_.steps[index_];
  f.line = s.line;
  f.step = step_name(index_);
  f.message = in_span_ ? "still in its span (until tick " + std::to_string(span_to_) + ")"
                       : "still waiting for its trigger (next hold at tick " + std::to_string(next_hold()) + ")";
  return f;
}

}  // namespace legged::launch::scenario
