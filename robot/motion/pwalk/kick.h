// The kick, walk type 2 (seed section 6.4; appendix "Kick", posa[set][joint]
// of the seed's PWalk.h): two sets of absolute leg joint positions played in
// sequence, each held for kKickFramesPerSet frames. The seed's tuned values
// are not in the report; these are made up to be plausible for the
// "scissors" action it describes (both fore-limbs brought down together on a
// ball held against the chest, front body low):
//   set 0 "raise":  front legs swung up and forward over the ball (A2 +100,
//                   knee 30), rear legs crouched (A2 -15, knee 95) so the
//                   chest stays low.
//   set 1 "strike": front legs swung down and back together (A2 +20, knee
//                   10), driving the ball forward; rear legs unchanged.
// Both sets keep A1 at +10 deg (paws slightly out, clear of the ball's
// sides). All values are inside the joint limits of common/body/leg_kinematics.h.
// Servo speed does the smoothing, as on the robot. Pure data.
#pragma once

#include <array>

namespace legged::robot::pwalk {

constexpr int kKickSets = 2;
constexpr int kKickFramesPerSet = 25;  // 0.2 s each, 0.4 s for the kick
constexpr int kKickFrames = kKickSets * kKickFramesPerSet;

// Per set: FL, FR, RL, RR x (A1, A2, A3), radians.
const std::array<std::array<double, 12>, kKickSets>& kick_sets_rad();

}  // namespace legged::robot::pwalk
