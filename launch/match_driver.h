// A driver of a running `legged match` from inside the launcher (the
// scenario runner, launch/scenario/). With MatchOptions::driver set, the
// referee runs --gated (referee/app/tick_gate.h): it decides a tick only
// when the driver grants it, so the driver's commands take effect at the
// ticks it chooses and the match stays deterministic.
#pragma once

namespace legged::launch {

class Supervisor;

class MatchDriver {
 public:
  virtual ~MatchDriver() = default;
  // Called in every round of the supervision loop in place of its 20 ms
  // sleep; must return within about 20 ms. It may inject faults into
  // `sup` or abort the match through it.
  virtual void drive(Supervisor& sup) = 0;
};

}  // namespace legged::launch
