#include "referee/app/referee_tick.h"

namespace legged::referee {

bool RefereeTick::publish(const legged::msg::WorldTruth& m, const TruthView& truth, const RefereeStep& step) {
  publisher_.begin_tick();
  bool ok = true;
  for (const ControlRequest& c : step.controls) ok = publisher_.control(c, truth.tick) && ok;
  ok = publisher_.maybe_publish_state(step.state, truth.tick) && ok;
  ok = publisher_.tick_done(truth.tick) && ok;
  record_.on_tick(m, step);
  return ok;
}

}  // namespace legged::referee
