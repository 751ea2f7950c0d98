#include "worldsim/camera/world_scene.h"

namespace legged::worldsim {

Scene scene_of(const World& world) {
  Scene scene;
  scene.ball_m = world.ball().position_m;
  for (int id = 0; id < kMaxRobots; ++id) {
    const RobotState& r = world.robot(id);
    scene.robots[id] = SceneRobot{r.id, r.pose, r.head_tilt_rad, r.head_pan_rad, r.active};
  }
  return scene;
}

}  // namespace legged::worldsim
