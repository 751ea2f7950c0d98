// The match's clock, defined once for every layer (DESIGN section 4: the
// seed's 25 Hz camera; its 8 ms effector frames).
//
//   kTickS             one lockstep tick: one camera frame, one robot cycle;
//   kSubstepsPerTick   effector frames per tick (the world steps its physics
//                      once per frame);
//   kEffectorFrameS    one effector frame.
//
// Units: seconds. kEffectorFrameS is written as its own literal (not
// kTickS / kSubstepsPerTick): the walk and the leg model have always used
// exactly 0.008, and a quotient may differ in its last bit.
#pragma once

namespace legged {

constexpr double kTickS = 0.040;
constexpr int kSubstepsPerTick = 5;
constexpr double kEffectorFrameS = 0.008;

}  // namespace legged
