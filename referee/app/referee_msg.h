// The referee's sample conversions, shared by the referee process and the
// in-process match (engine/), so that both decide on exactly the same
// values.
//
// Units: SI, as on the wire. Thread-safety: free functions on values.
#pragma once

#include "referee.h"
#include "referee/rules/referee_core.h"
#include "world.h"

namespace legged::referee {

// The referee's view of a WorldTruth. *valid is false when the ball is not
// finite or a robot id is out of range (that robot is skipped).
TruthView to_truth_view(const legged::msg::WorldTruth& m, bool* valid);

// A decision of the referee as a RefereeEvent (no command id); text fields
// are cut to the IDL's bounds.
void to_event_msg(const GameEvent& e, legged::msg::RefereeEvent* m);
// The answer to an operator command as a RefereeEvent ("applied" or
// "rejected", under the command's id).
void to_answer_msg(const OrderAnswer& a, legged::msg::RefereeEvent* m);

RefereeOrder to_order(const legged::msg::RefereeCommand& c);

}  // namespace legged::referee
