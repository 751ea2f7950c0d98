// The body motion the motion stage estimates for one tick (PWalk's
// odometry, seed 6.5): the motion stage's output and the world model's
// input. Robot frame at the start of the tick: metres, radians
// counter-clockwise. Plain value.
#pragma once

namespace legged::robot {

struct Odometry {
  double dx_m = 0.0;            // robot frame at the start of the tick
  double dy_m = 0.0;
  double dheading_rad = 0.0;
};

}  // namespace legged::robot
